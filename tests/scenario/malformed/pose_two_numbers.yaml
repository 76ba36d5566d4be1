# Malformed: a goal pose without a yaw
name: bad
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1]}]
