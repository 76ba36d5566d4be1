# Malformed: a key that is not in DESIGN.md §3.1 (localization)
name: bad
duration: 10
localization: loam
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
