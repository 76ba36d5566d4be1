# A pedestrian paces back and forth across a 3.6 m corridor at 0.6 m/s: wide enough that a
# window opens behind the pacer near either wall. The robot must wait out of reach beside the
# pacer's track, then walk through behind it as it leaves that wall (bounded crossing,
# docs/pedestrians.md), not stand in its track.
name: pacing_wide_corridor
description: One pedestrian pacing across a 3.6 m corridor the robot walks down.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 3.6]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[5.0, 0.4], [5.0, 3.2]], speed: 0.6, start: 0.0, mode: pingpong}}
robot:
  start: [1.0, 1.8, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 1.8, 0.0]}
