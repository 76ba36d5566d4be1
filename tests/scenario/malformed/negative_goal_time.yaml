# Malformed: a negative goal time
name: bad
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: -1, pose: [1, 1, 0]}]
