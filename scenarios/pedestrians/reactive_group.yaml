# Three reactive pedestrians cross the room together in front of the robot.
name: reactive_group
description: A group of three social-force pedestrians crossing the robot's route.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 5.0]]
  obstacles:
    - {shape: cylinder, xy: [4.6, 0.4], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [4.6, 4.7], desired_speed: 0.7, start: 2.0}}
    - {shape: cylinder, xy: [5.3, 0.4], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [5.3, 4.7], desired_speed: 0.7, start: 2.0}}
    - {shape: cylinder, xy: [4.9, 1.1], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [4.9, 4.7], desired_speed: 0.7, start: 2.0}}
robot:
  start: [1.0, 2.5, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 2.5, 0.0]}
