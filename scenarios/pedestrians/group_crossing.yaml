# A group of three crosses the room together in front of the robot.
name: group_crossing
description: Three pedestrians crossing the robot's route as a group.
seed: 1
duration: 60
world:
  walls: [[0.0, 0.0], [10.0, 5.0]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[4.6, 0.4], [4.6, 4.6]], speed: 0.6, start: 2.0, mode: once}}
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[5.3, 0.4], [5.3, 4.6]], speed: 0.6, start: 2.4, mode: once}}
    - {shape: cylinder, radius: 0.25, height: 1.7, motion: {waypoints: [[4.9, 0.4], [4.9, 4.6]], speed: 0.6, start: 3.3, mode: once}}
robot:
  start: [1.0, 2.5, 0.0]
goals:
  - {time: 0.0, pose: [9.0, 2.5, 0.0]}
