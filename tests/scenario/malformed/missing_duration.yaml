# Malformed: no duration
name: bad
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
