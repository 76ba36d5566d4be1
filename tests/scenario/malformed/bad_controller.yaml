# Malformed: an unknown controller
name: bad
duration: 10
robot: {start: [0, 0, 0], controller: atlas}
goals: [{time: 0, pose: [1, 1, 0]}]
