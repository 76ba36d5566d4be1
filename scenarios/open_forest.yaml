# An open field with eight thin trees (cylinders r = 0.10-0.15 m) and no walls: few planes for
# LOAM to hold on to, gaps of 1-2 m to walk through. Guards LOAM's accuracy outside rooms.
name: open_forest
description: Open field, eight thin trees, no walls; goal 8.5 m ahead through the trees.
seed: 3
duration: 90
world:
  obstacles:
    - {shape: cylinder, xy: [2.0, 0.4], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [3.2, -0.8], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [4.1, 0.9], radius: 0.1, height: 2.0}
    - {shape: cylinder, xy: [5.0, -0.2], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [6.3, 0.6], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [7.0, -1.0], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [2.8, 1.6], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [5.6, 1.7], radius: 0.12, height: 2.0}
robot:
  start: [0.0, 0.0, 0.0]
goals:
  - {time: 0.0, pose: [8.5, 0.0, 0.0]}
