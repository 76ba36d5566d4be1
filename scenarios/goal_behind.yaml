# The goal lies behind the robot, facing the other way: it has to turn around (the rear camera
# has seen the way) and arrive with the goal's heading; then a second goal brings it back.
name: goal_behind
description: Goal 3 m behind the robot with the opposite heading, then back to the start.
seed: 17
duration: 90
world:
  walls: [[-4.0, -2.0], [4.0, 2.0]]
  obstacles:
    - {shape: cylinder, xy: [-1.5, 0.6], radius: 0.2, height: 1.2}
robot:
  start: [1.5, 0.0, 0.0]
goals:
  - {time: 0.0, pose: [-2.5, 0.0, 3.14159]}
  - {time: 40.0, pose: [1.5, 0.0, 0.0]}
