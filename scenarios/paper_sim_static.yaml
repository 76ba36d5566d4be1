# Paper experiment "sim 1" (Donca, Beokhaimook, Hereid, "Real-Time Navigation for Bipedal Robots
# in Dynamic Environments", Sec. IV; docs/architecture.md): a 6 m x 6 m room with nine static
# cylinders of radius 0.15 m evenly spaced (3 x 3 grid at 1.5 / 3.0 / 4.5 m), unknown to the robot at the
# start. The robot starts in one corner with a goal across the room; a second goal is given
# mid-run. In the paper the goal is reached at t ~ 50 s.
name: paper_sim_static
description: >-
  Paper sim 1: 6 x 6 m room, nine static cylinders (r = 0.15 m) on a 3 x 3 grid;
  goal across the room, a second goal given at t = 25 s.
seed: 7
duration: 120
world:
  walls: [[0.0, 0.0], [6.0, 6.0]]
  obstacles:
    - {shape: cylinder, xy: [1.5, 1.5], radius: 0.15, height: 1.5}
    - {shape: cylinder, xy: [3.0, 1.5], radius: 0.15, height: 1.5}
    - {shape: cylinder, xy: [4.5, 1.5], radius: 0.15, height: 1.5}
    - {shape: cylinder, xy: [1.5, 3.0], radius: 0.15, height: 1.5}
    - {shape: cylinder, xy: [3.0, 3.0], radius: 0.15, height: 1.5}
    - {shape: cylinder, xy: [4.5, 3.0], radius: 0.15, height: 1.5}
    - {shape: cylinder, xy: [1.5, 4.5], radius: 0.15, height: 1.5}
    - {shape: cylinder, xy: [3.0, 4.5], radius: 0.15, height: 1.5}
    - {shape: cylinder, xy: [4.5, 4.5], radius: 0.15, height: 1.5}
robot:
  start: [0.5, 0.5, 0.785]        # south-west corner, facing the room's diagonal
  controller: standin
goals:
  - {time: 0.0, pose: [5.5, 5.5, 0.785]}    # across the room (the straight line is blocked)
  - {time: 25.0, pose: [5.5, 0.5, -1.571]}  # the second goal, given mid-run (preempts the first)
success: {xy_tolerance: 0.2, yaw_tolerance: 0.2}
