# Malformed: robot without a start pose
name: bad
duration: 10
robot: {controller: standin}
goals: [{time: 0, pose: [1, 1, 0]}]
