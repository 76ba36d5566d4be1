# Malformed: a list as a key under nav (used to say "line 1, column 1: bad conversion")
name: bad
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
nav:
  max_vel_x: 0.3
  ? [a, b]
  : 3
