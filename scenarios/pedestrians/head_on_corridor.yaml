# Head-on in a 3 m corridor: a pedestrian walks straight down the robot's line; the robot steps
# to one side and passes.
name: head_on_corridor
description: A pedestrian coming head-on down a 3 m corridor.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [12.0, 3.0]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[11.5, 1.4], [0.4, 1.4]], speed: 0.8, start: 1.0, mode: once}}
robot:
  start: [1.0, 1.5, 0.0]
goals:
  - {time: 0.0, pose: [11.0, 1.5, 0.0]}
