# Malformed: no robot
name: bad
duration: 10
goals: [{time: 0, pose: [1, 1, 0]}]
