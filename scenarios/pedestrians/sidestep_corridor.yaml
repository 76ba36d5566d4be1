# A 1.8 m corridor with a pedestrian coming head-on: with sidestepping (TEB omnidirectional,
# teb_local_planner's max_vel_y > 0 and a small weight_kinematics_nh) the robot steps aside
# without turning. Same world as pacing_corridor's width class.
name: sidestep_corridor
description: Stepping aside for a head-on pedestrian in a 1.8 m corridor (sidestepping on).
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [12.0, 1.8]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[11.5, 0.6], [0.4, 0.6]], speed: 0.6, start: 1.0, mode: once}}
robot:
  start: [1.0, 0.9, 0.0]
goals:
  - {time: 0.0, pose: [11.0, 0.9, 0.0]}
nav: {max_vel_y: 0.2, acc_lim_y: 0.2, weight_kinematics_nh: 1.0}
