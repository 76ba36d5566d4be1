# Malformed: an obstacle that vanishes before it appears
name: bad
duration: 10
world:
  obstacles:
    - {shape: cylinder, xy: [3, 3], radius: 0.2, height: 1.0, appear: 5, vanish: 2}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
