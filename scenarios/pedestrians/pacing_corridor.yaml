# A pedestrian paces back and forth across a 2.4 m corridor (issue 17's failure): the robot must
# wait at a safe distance and pass behind it, not stop, back off and replan.
name: pacing_corridor
description: One pedestrian pacing across a 2.4 m corridor the robot walks down.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 2.4]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[5.0, 0.4], [5.0, 2.0]], speed: 0.6, start: 0.0, mode: pingpong}}
robot:
  start: [1.0, 1.2, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 1.2, 0.0]}
