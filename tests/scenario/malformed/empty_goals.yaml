# Malformed: an empty goal list
name: bad
duration: 10
robot: {start: [0, 0, 0]}
goals: []
