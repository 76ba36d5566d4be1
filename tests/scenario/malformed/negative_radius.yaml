# Malformed: a negative radius on the third obstacle
name: bad
duration: 10
world:
  obstacles:
    - {shape: cylinder, xy: [3, 3], radius: 0.2, height: 1.0}
    - {shape: box, xy: [5, 5], size: [0.5, 0.5], height: 1.0}
    - {shape: cylinder, xy: [3, 6], radius: -0.1, height: 1.0}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
