# A pedestrian comes through a 1 m doorway towards the robot, which is about to go through it.
name: doorway
description: A pedestrian coming through the doorway the robot has to pass.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 5.0]]
  obstacles:
    - {shape: box, xy: [5.0, 1.0], size: [0.2, 2.0], height: 1.5}
    - {shape: box, xy: [5.0, 4.0], size: [0.2, 2.0], height: 1.5}
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[8.5, 2.5], [5.0, 2.5], [1.5, 4.0]], speed: 0.6, start: 3.0, mode: once}}
robot:
  start: [1.0, 2.5, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 2.5, 0.0]}
