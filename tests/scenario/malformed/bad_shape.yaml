# Malformed: an unknown shape
name: bad
duration: 10
world:
  obstacles:
    - {shape: sphere, xy: [3, 3], radius: 0.2, height: 1.0}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
