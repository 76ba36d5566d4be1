# Malformed: a zero success tolerance
name: bad
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
success: {xy_tolerance: 0.0}
