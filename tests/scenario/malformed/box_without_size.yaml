# Malformed: a box without a size
name: bad
duration: 10
world:
  obstacles:
    - {shape: box, xy: [3, 3], height: 1.0}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
