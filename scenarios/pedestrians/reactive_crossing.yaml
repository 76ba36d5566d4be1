# Two reactive (social-force) pedestrians cross a 4 m hall in opposite directions ahead of the
# robot; they see the robot and each other.
name: reactive_crossing
description: Two social-force pedestrians crossing the robot's route from both sides.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 4.0]]
  obstacles:
    - {shape: cylinder, xy: [4.0, 0.4], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [4.5, 3.8], desired_speed: 0.8, start: 1.0}}
    - {shape: cylinder, xy: [6.5, 3.6], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [6.0, 0.2], desired_speed: 0.8, start: 3.0}}
robot:
  start: [1.0, 2.0, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 2.0, 0.0]}
