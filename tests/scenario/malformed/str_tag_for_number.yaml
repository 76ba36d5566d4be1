# Malformed: an explicit tag that contradicts the type (a string where a number is expected)
name: bad
duration: !!str 90
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
