# A wall across the room with a 1.0 m doorway (Digit's footprint is 0.6 m wide): the planner must
# find the opening and the local planner pass it without touching the door frame.
name: narrow_doorway
description: Two rooms joined by a 1.0 m doorway off the straight line between start and goal.
seed: 3
duration: 90
world:
  walls: [[0.0, 0.0], [8.0, 5.0]]
  obstacles:
    - {shape: box, xy: [4.0, 1.1], size: [0.2, 2.2], height: 1.5}   # wall from y=0 to 2.2
    - {shape: box, xy: [4.0, 4.1], size: [0.2, 1.8], height: 1.5}   # wall from y=3.2 to 5.0
robot:
  start: [1.0, 1.0, 0.0]
goals:
  - {time: 0.0, pose: [7.0, 1.0, 0.0]}
