// Geom groups and collision bits shared by the robot model (models/digit.xml) and the world.
// MuJoCo collides geoms a, b when (a.contype & b.conaffinity) || (b.contype & a.conaffinity).
//   robot collision geoms: group 1, contype 1, conaffinity 2
//   walls and obstacles:   group 0, contype 2, conaffinity 1
//   floor:                 group 0, contype 0, conaffinity 0
// So the only contacts MuJoCo ever reports are robot–obstacle and robot–wall: each one is a
// collision. Sensors ray-cast group 0 only, so they never see the robot.
#pragma once

namespace bipednav::sim {

constexpr int kWorldGeomGroup = 0;
constexpr int kRobotCollisionGroup = 1;
constexpr int kRobotDecorGroup = 2;
constexpr int kOverlayGeomGroup = 3;

}  // namespace bipednav::sim
