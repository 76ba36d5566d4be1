# Malformed: a second YAML document (it would be ignored silently)
name: bad
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
---
name: other
