# A pedestrian paces across a 2.8 m hall at 0.5 m/s (issue 17): the robot must find the lane
# beside the wall the pacer is leaving, wait there out of reach and cross behind it; the marks
# the pacer leaves where it turns by that wall must not block the lane.
name: pacing_narrow_hall
description: One pedestrian pacing across a 2.8 m hall the robot crosses at a slant.
seed: 3
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 2.8]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[6.0, 0.4], [6.0, 2.4]], speed: 0.5, start: 1.0, mode: pingpong}}
robot:
  start: [1.0, 1.0, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 1.8, 0.0]}
