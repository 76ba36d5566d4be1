# A reactive pedestrian heads through a 1 m doorway towards the robot's side of the wall.
name: reactive_doorway
description: A social-force pedestrian coming through the doorway the robot has to pass.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 5.0]]
  obstacles:
    - {shape: box, xy: [5.0, 1.0], size: [0.2, 2.0], height: 1.5}
    - {shape: box, xy: [5.0, 4.0], size: [0.2, 2.0], height: 1.5}
    - {shape: cylinder, xy: [8.5, 2.5], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [2.0, 2.5], desired_speed: 0.7, start: 3.0}}
robot:
  start: [1.0, 2.5, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 2.5, 0.0]}
