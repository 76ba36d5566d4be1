# A U-shaped trap opening towards the robot, between it and the goal, unknown at the start: the
# straight route leads into the U; once its back wall is seen, D* Lite must repair the path
# around it.
name: u_trap
description: A U-shaped trap between start and goal; the robot has to back out or go around.
seed: 5
duration: 120
world:
  walls: [[0.0, 0.0], [10.0, 8.0]]
  obstacles:
    - {shape: box, xy: [6.0, 4.0], size: [0.2, 3.0], height: 1.2}   # back of the U
    - {shape: box, xy: [5.0, 5.4], size: [2.0, 0.2], height: 1.2}   # upper arm
    - {shape: box, xy: [5.0, 2.6], size: [2.0, 0.2], height: 1.2}   # lower arm
robot:
  start: [1.5, 4.0, 0.0]
goals:
  - {time: 0.0, pose: [8.5, 4.0, 0.0]}
