# Malformed: a key given twice
name: bad
duration: 10
duration: 20
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
