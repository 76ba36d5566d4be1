# Malformed: a start 1e15 m away (the pose could no longer change in doubles)
name: bad
duration: 10
robot: {start: [1e15, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
