# A slow walker (0.2 m/s) ahead on the robot's line in a 3 m corridor: the robot overtakes it.
name: overtaking
description: Overtaking a slow walker in a 3 m corridor.
seed: 1
duration: 70
world:
  walls: [[0.0, 0.0], [14.0, 3.0]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[3.0, 1.4], [13.6, 1.4]], speed: 0.2, start: 0.0, mode: once}}
robot:
  start: [1.0, 1.5, 0.0]
goals:
  - {time: 0.0, pose: [12.0, 1.5, 0.0]}
