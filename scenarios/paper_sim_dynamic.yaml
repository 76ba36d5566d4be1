# Paper experiment "sim 2" (Donca, Beokhaimook, Hereid, Sec. IV; docs/architecture.md): the
# sim 1 world plus a dynamic obstacle that blocks the robot's path at t ~ 6 s. In the paper the robot stops,
# reverses until a viable trajectory exists (t ~ 12 s), then goes on; goal reached at t ~ 30 s.
#
# Here a cylinder (r = 0.25 m) comes down the free corridor x = 2.25 m from the far side of the
# room and stops at [2.25, 2.5], in the gap between the cylinders at [1.5, 3.0] and [3.0, 3.0],
# which lies on the robot's way along the diagonal: it arrives at t = 0.5 + 2.75 / 0.5 = 6.0 s
# and stays there (mode once), so the robot has to back off and go around.
name: paper_sim_dynamic
description: >-
  Paper sim 2: the sim 1 world plus a cylinder that moves into the robot's path and stops
  there at t = 6 s.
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
    - shape: cylinder              # the dynamic obstacle
      radius: 0.25
      height: 1.7
      motion:
        waypoints: [[2.25, 5.25], [2.25, 2.5]]
        speed: 0.5
        start: 0.5
        mode: once
robot:
  start: [0.5, 0.5, 0.785]
  controller: standin
goals:
  - {time: 0.0, pose: [5.5, 5.5, 0.785]}
success: {xy_tolerance: 0.2, yaw_tolerance: 0.2}
