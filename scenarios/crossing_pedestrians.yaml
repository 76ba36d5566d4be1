# Two pedestrians (r = 0.25 m cylinders) walk back and forth across the robot's route at
# 0.5 m/s, out of phase: the robot must wait or weave, never touching them.
name: crossing_pedestrians
description: Two pedestrians pacing across the corridor the robot has to walk down.
seed: 11
duration: 120
world:
  walls: [[0.0, 0.0], [10.0, 5.0]]
  obstacles:
    - shape: cylinder
      radius: 0.25
      height: 1.7
      motion: {waypoints: [[3.5, 0.6], [3.5, 4.4]], speed: 0.5, start: 0.0, mode: pingpong}
    - shape: cylinder
      radius: 0.25
      height: 1.7
      motion: {waypoints: [[6.5, 4.4], [6.5, 0.6]], speed: 0.5, start: 2.0, mode: pingpong}
robot:
  start: [1.0, 2.5, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 2.5, 0.0]}
