# Someone walks into the route, stands there for 8 s, then walks off (one cylinder until it
# vanishes, another that appears in its place and leaves).
name: stop_in_path
description: A pedestrian stopping in the robot's route and walking off again.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 4.0]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, vanish: 12.0, motion: {waypoints: [[5.0, 0.4], [5.0, 2.0]], speed: 0.6, start: 1.0, mode: once}}
    - {shape: cylinder, radius: 0.25, height: 1.7, appear: 12.0, motion: {waypoints: [[5.0, 2.0], [5.0, 3.6]], speed: 0.6, start: 12.0, mode: once}}
robot:
  start: [1.0, 2.0, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 2.0, 0.0]}
