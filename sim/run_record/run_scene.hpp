// The SceneUpdate entities of a run (run_channels.hpp), in the paper's figure colours
// (sim/render/overlay_scene.hpp): global path red, TEB trajectory green, current goal red and
// other goals blue, the estimate as a red arrow. Lengths m, angles rad, times sim s.
#pragma once

#include <vector>

#include "nav/common/pose2d.hpp"
#include "nav/perception/moving_obstacle_tracker.hpp"
#include "nav/planning/teb/teb_planner.hpp"
#include "sim/record/scene_update.hpp"
#include "sim/scenario/obstacle_motion.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

/// The scenario's obstacles in their `states` at `t` (World::obstacle_states) with their true shapes (static ones
/// blue-grey, moving ones orange) and the room's walls (0.1 m thick, 1.5 m high); frame world.
record::SceneEntity ObstaclesEntity(const Scenario& scenario, const std::vector<ObstacleState>& states, double t);
/// Every goal as a disc of the success tolerance with an arrow along its yaw; the current one
/// (`goal_index`) red, the others blue; frame world.
record::SceneEntity GoalsEntity(const Scenario& scenario, int goal_index, double t);
/// The robot: a translucent footprint cylinder from the floor to 0.5 m above the base, locked to
/// base_link_truth, and a red arrow locked to base_link (the estimate).
std::vector<record::SceneEntity> RobotEntities(double footprint_radius, double base_height, double t);
/// Tracked moving obstacles predicted to `t` with their velocity (arrow length: 1 s of travel)
/// and a label "id  speed m/s"; frame odom.
record::SceneEntity MoversEntity(const std::vector<perception::TrackedObstacle>& movers, double t);
/// The executive's current global path as a red line 2 cm above the floor; frame odom.
record::SceneEntity GlobalPathEntity(const std::vector<Pose2D>& path, double t);
/// TEB's selected trajectory (green) and its other homotopy alternatives (thin grey); odom.
record::SceneEntity TrajectoryEntity(const planning::TebPlan& plan, double t);

}  // namespace bipednav::sim
