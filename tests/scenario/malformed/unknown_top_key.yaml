# Malformed: a key that is not in docs/scenario-format.md (localization)
name: bad
duration: 10
localization: loam
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
