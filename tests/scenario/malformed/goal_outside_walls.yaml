# Malformed: the second goal outside the walls
name: bad
duration: 30
world:
  walls: [[0, 0], [6, 6]]
robot: {start: [1, 1, 0]}
goals:
  - {time: 0, pose: [5, 5, 0]}
  - {time: 10, pose: [7, 5, 0]}
