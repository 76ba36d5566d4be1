# Malformed: a NaN height
name: bad
duration: 10
world:
  obstacles:
    - {shape: cylinder, xy: [3, 3], radius: 0.2, height: .nan}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
