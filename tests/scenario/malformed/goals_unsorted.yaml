# Malformed: goal times that decrease
name: bad
duration: 30
robot: {start: [0, 0, 0]}
goals:
  - {time: 10, pose: [1, 1, 0]}
  - {time: 5, pose: [2, 2, 0]}
