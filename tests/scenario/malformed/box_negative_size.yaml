# Malformed: a box with a negative side
name: bad
duration: 10
world:
  obstacles:
    - {shape: box, xy: [3, 3], size: [1.0, -0.5], height: 1.0}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
