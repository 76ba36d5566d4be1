# Paper experiment "hw 2" (Donca, Beokhaimook, Hereid, Sec. IV; docs/architecture.md): as hw 1,
# but the second box is a moving obstacle, hidden behind the first until t ~ 6 s, then crossing the
# planned path, at rest from t ~ 15 s. In the paper the goal is reached at t ~ 38 s.
#
# Box B (1.0 x 0.5 m, 0.8 m tall) waits right behind box A (1.2 m tall, so neither the pelvis
# cameras nor the LiDAR on the torso see B over A from the start), sets off at t = 6 s towards
# +y across the route that passes A on its left side, and stops at [4.9, 5.8] at
# t = 6 + 1.8 / 0.2 = 15 s.
name: paper_hw_dynamic
description: >-
  Paper hw 2: the hw 1 room; the second box leaves its hiding place behind the first at
  t = 6 s, crosses the planned path and rests from t = 15 s.
seed: 7
duration: 120
world:
  walls: [[0.0, 0.0], [10.0, 8.0]]
  obstacles:
    - {shape: box, xy: [4.0, 4.0], size: [0.5, 1.0], height: 1.2, yaw: 0.0}   # box A
    - shape: box                                                            # box B, moving
      size: [1.0, 0.5]
      height: 0.8
      motion:
        waypoints: [[4.9, 4.0], [4.9, 5.8]]
        speed: 0.2
        start: 6.0
        mode: once
robot:
  start: [1.0, 4.3, 0.0]
  controller: standin
goals:
  - {time: 0.0, pose: [9.0, 4.0, 0.0]}
success: {xy_tolerance: 0.2, yaw_tolerance: 0.2}
