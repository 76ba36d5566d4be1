// Builds the MJCF of a scenario's world around the robot model: ground, room walls and static
// obstacles, and every obstacle that moves, appears or vanishes as a mocap body (named
// "obstacle_<index>") whose pose the World sets from the obstacle's schedule. The walls and the
// static obstacles are the geoms of static bodies (no joint, welded to the world) written last in
// <worldbody>, so that their geoms are the model's last ones: the World poses them once and
// leaves them out of each step's kinematics (world.hpp). They are tiled: the geoms whose centre
// lies in one kStaticTileSize square of the ground form one body, "static_world_<k>" (k from 0
// in tile order), so MuJoCo 2.2.2's collision pass, which pairs bodies by their bounding boxes and
// then loops over every geom pair of two overlapping bodies, meets only the tiles around the
// robot instead of every static geom of the world (the loop grew with the world).
// Walls: four boxes outside the room rectangle (inner faces on its edges), 0.1 m thick, 1.5 m
// high. Obstacle i's geom is named "obstacle_<i>" whichever kind it is.
#pragma once

#include <string>

#include "nav/common/result.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

constexpr double kWallThickness = 0.1;  // m
constexpr const char* kStaticWorldBodyPrefix = "static_world_";  // + tile index
constexpr double kStaticTileSize = 4.0;  // m, side of a static body's square
constexpr double kWallHeight = 1.5;     // m

/// Colours (linear RGBA) of the world's geoms, for pictures and their legends.
inline constexpr float kCylinderRgba[4] = {0.85F, 0.45F, 0.15F, 1.0F};
inline constexpr float kBoxRgba[4] = {0.35F, 0.55F, 0.85F, 1.0F};
inline constexpr float kWallRgba[4] = {0.75F, 0.75F, 0.72F, 1.0F};

/// Whether an obstacle needs a mocap body (it moves, appears late or vanishes).
bool NeedsMocap(const Obstacle& obstacle);

/// The robot MJCF text with the world spliced into its <worldbody>; fails if the robot text has
/// no <worldbody>.
Result<std::string> BuildWorldXml(const Scenario& scenario, const std::string& robot_mjcf);

}  // namespace bipednav::sim
