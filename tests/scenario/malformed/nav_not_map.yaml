# Malformed: nav overrides given as a list
name: bad
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
nav: [max_vel_x, 0.5]
