# A reactive pedestrian walks head-on down a 3 m corridor towards the robot's start.
name: reactive_head_on
description: A social-force pedestrian coming head-on in a 3 m corridor.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [12.0, 3.0]]
  obstacles:
    - {shape: cylinder, xy: [11.5, 1.4], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [0.5, 1.5], desired_speed: 0.9, start: 1.0}}
robot:
  start: [1.0, 1.5, 0.0]
goals:
  - {time: 0.0, pose: [11.0, 1.5, 0.0]}
