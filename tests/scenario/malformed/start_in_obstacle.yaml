# Malformed: the start pose inside a static cylinder
name: bad
duration: 10
world:
  obstacles:
    - {shape: cylinder, xy: [1.2, 1.0], radius: 0.15, height: 1.0}
robot: {start: [1.0, 1.0, 0]}
goals: [{time: 0, pose: [4, 4, 0]}]
