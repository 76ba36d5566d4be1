# Malformed: walls whose min corner is above the max corner
name: bad
duration: 10
world:
  walls: [[6, 0], [0, 6]]
robot: {start: [1, 1, 0]}
goals: [{time: 0, pose: [2, 2, 0]}]
