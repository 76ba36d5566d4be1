# Malformed: a cylinder given a box size
name: bad
duration: 10
world:
  obstacles:
    - {shape: cylinder, xy: [3, 3], radius: 0.2, size: [1, 1], height: 1.0}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
