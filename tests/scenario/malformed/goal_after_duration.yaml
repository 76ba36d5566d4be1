# Malformed: a goal given after the timeout
name: bad
duration: 30
robot: {start: [0, 0, 0]}
goals:
  - {time: 0, pose: [1, 1, 0]}
  - {time: 45, pose: [2, 2, 0]}
