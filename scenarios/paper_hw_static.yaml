# Paper experiment "hw 1" (Donca, Beokhaimook, Hereid, Sec. IV; docs/architecture.md): the
# hardware test in a 10 m x 8 m room with two static boxes, 0.5 m x 1.0 m and 1.0 m x 0.5 m, between the start
# and the goal. In the paper the goal is reached at t ~ 34 s.
#
# Box A (0.5 x 1.0, 1.2 m tall) stands on the straight line from the start to the goal; box B
# (1.0 x 0.5, 0.8 m tall) further on, offset to the right of that line. The start is slightly
# left of the line through A's centre, so the shortest way passes A on its left (+y) side.
name: paper_hw_static
description: >-
  Paper hw 1: 10 x 8 m room, static boxes 0.5 x 1.0 m and 1.0 x 0.5 m between start and goal.
seed: 7
duration: 120
world:
  walls: [[0.0, 0.0], [10.0, 8.0]]
  obstacles:
    - {shape: box, xy: [4.0, 4.0], size: [0.5, 1.0], height: 1.2, yaw: 0.0}   # box A
    - {shape: box, xy: [6.5, 3.0], size: [1.0, 0.5], height: 0.8, yaw: 0.0}   # box B
robot:
  start: [1.0, 4.3, 0.0]
  controller: standin
goals:
  - {time: 0.0, pose: [9.0, 4.0, 0.0]}
success: {xy_tolerance: 0.2, yaw_tolerance: 0.2}
