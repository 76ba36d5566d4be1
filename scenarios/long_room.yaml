# A long 20 m x 3 m hall with boxes alternating sides: slalom over a distance where odometry
# drift would show, and the global map has to grow beyond its initial bounds.
name: long_room
description: A 20 m long hall with boxes alternating on both sides.
seed: 13
duration: 150
world:
  walls: [[0.0, 0.0], [20.0, 3.0]]
  obstacles:
    - {shape: box, xy: [4.0, 0.6], size: [0.6, 1.2], height: 1.0}
    - {shape: box, xy: [8.0, 2.4], size: [0.6, 1.2], height: 1.0}
    - {shape: box, xy: [12.0, 0.6], size: [0.6, 1.2], height: 1.0}
    - {shape: box, xy: [16.0, 2.4], size: [0.6, 1.2], height: 1.0}
    - {shape: cylinder, xy: [10.0, 1.5], radius: 0.15, height: 1.2}
robot:
  start: [1.0, 1.5, 0.0]
goals:
  - {time: 0.0, pose: [19.0, 1.5, 0.0]}
