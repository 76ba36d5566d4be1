# A fast walker (1.2 m/s) comes from behind and overtakes the robot 0.8 m to its side.
name: overtaken
description: Being overtaken by a fast walker in a 3 m corridor.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [12.0, 3.0]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[0.4, 0.7], [11.6, 0.7]], speed: 1.2, start: 3.0, mode: once}}
robot:
  start: [1.0, 1.5, 0.0]
goals:
  - {time: 0.0, pose: [11.0, 1.5, 0.0]}
