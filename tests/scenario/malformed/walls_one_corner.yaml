# Malformed: walls with one corner only
name: bad
duration: 10
world:
  walls: [[0, 0]]
robot: {start: [1, 1, 0]}
goals: [{time: 0, pose: [2, 2, 0]}]
