# Malformed: a goal on a static box
name: bad
duration: 30
world:
  obstacles:
    - {shape: box, xy: [4, 4], size: [1.0, 0.5], height: 1.0, yaw: 0.5}
robot: {start: [1, 1, 0]}
goals:
  - {time: 0, pose: [4.2, 4.1, 0]}
