# Malformed: a zero duration
name: bad
duration: 0
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
