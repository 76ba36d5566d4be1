# Malformed: a name outside [a-z0-9_]+
name: Paper-Sim
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
