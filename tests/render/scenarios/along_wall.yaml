# The chase camera's hard case (tests/render/chase_camera_test.cpp, issue 19): the robot starts
# with a tall box and the west wall behind it (where the camera would usually sit), walks east
# along the south wall, and turns left at the east wall, where the camera's usual place is
# behind the south wall. Also runnable closed-loop:
#   bipednav run tests/render/scenarios/along_wall.yaml --video along_wall.mp4
name: along_wall
description: route along a room wall, a tall box behind the start, a left turn at the far wall
duration: 60
world:
  walls: [[0.0, 0.0], [8.0, 5.0]]
  obstacles:
    - {shape: box, xy: [0.6, 0.6], size: [0.4, 0.4], height: 2.0}
robot:
  start: [1.5, 0.6, 0.0]
goals:
  - {time: 0.0, pose: [7.3, 4.2, 1.5708]}
