// Every parameter of the navigation stack in one place. Each sub-config is documented next to
// the class it configures, and its defaults are the ones bipednav runs with (no navigator-level
// overrides); where they depart from the paper or from teb_local_planner, the module's header
// says why:
//   - the global map is inflated (global_map.hpp) so that D* Lite never routes the robot through
//     a gap narrower than its footprint; the paper's map is two-state;
//   - RANSAC's inlier band is 8 cm (ransac_ground_segmenter.hpp: the simulated D430's far-range
//     noise); with the least-squares refit of the chosen plane and the 3x3 median of far depth
//     ranges (depth_median_filter.hpp) they raise the global map's IoU against the ground truth
//     from 0.77 to 0.95 in paper sim 1 (tests/integration/mapping_in_sim_test.cpp);
//   - TEB walks like the paper's differential robot (max_vel_y = 0); nav.max_vel_y > 0 makes it
//     omnidirectional, as teb_local_planner does for holonomic robots (planning::DriveModeOf);
//   - TEB's goal tolerances are tight (the executive judges arrival with the scenario's);
//   - footprint_radius is the one robot footprint: the inflation layers, TEB and the passing
//     modules hold copies of it, and the recovery's free-space check uses it. Likewise the
//     passing decision's cruise speed and acceleration and the executive's turn rate are TEB's
//     max_vel_x, acc_lim_x and max_vel_theta. SharedValues() lists every such copy: it sets
//     them together (WithFootprintRadius, the parameter table) and Navigator::Create refuses
//     copies that disagree (it overwrites nothing);
//   - localisation is proprioceptive odometry fused with degeneracy-aware LOAM
//     (nav/localization/localizer.hpp): the navigator never reads ground truth unless the
//     source is ground_truth.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "nav/executive/executive_config.hpp"
#include "nav/mapping/map_builder.hpp"
#include "nav/navigator/teb_local_planner.hpp"
#include "nav/localization/localizer.hpp"
#include "nav/odometry/localization_source.hpp"
#include "nav/planning/dstar/dstar_lite.hpp"
#include "nav/planning/dstar/path_smoother.hpp"
#include "nav/planning/teb/costgrid_obstacles.hpp"
#include "nav/planning/teb/teb_config.hpp"

namespace bipednav::nav {

struct NavigatorConfig {
  odometry::LocalizationSource localization = odometry::LocalizationSource::kLoam;
  double footprint_radius = 0.3;      // m, planar circle around the base (models/digit.urdf)
  double global_map_frequency = 2.0;  // Hz (paper)
  double local_map_frequency = 10.0;  // Hz (paper)
  // The navigator stops when its *estimate* is within this fraction of the scenario's goal
  // tolerances, so that the true pose (judged by the run) is inside them despite odometry error.
  double goal_tolerance_fraction = 0.5;
  mapping::MapBuilderConfig mapping;
  localization::LocalizerConfig localizer;  // odometry filter, LOAM, moving-point margin
  planning::DStarLiteConfig global_planner;
  planning::PathSmootherConfig path_smoother;
  planning::TebConfig local_planner;
  planning::CostGridObstacleConfig local_obstacles;
  // Time-aware passing of tracked movers (teb_local_planner.hpp); its robot radii, cruise speed
  // and acceleration are copies of footprint_radius and TEB's max_vel_x and acc_lim_x, set
  // together (WithFootprintRadius, the parameter table) and checked by Navigator::Create.
  TimeAwarePassingConfig passing;
  ExecutiveConfig executive;

  /// This config for a robot of footprint radius `r` (m): sets footprint_radius and every copy
  /// of it (SharedValues: both inflation layers, TEB, passing decision, head-on offset, stop in
  /// time).
  NavigatorConfig WithFootprintRadius(double r) const;
};

/// A value several modules keep a copy of: the robot's footprint radius, TEB's limits that
/// time-aware passing and the executive count on, and the reaction time and braking that stop in
/// time and the evasion both count on. `key` names it (the parameter table's key,
/// nav. omitted), `value` is where it lives, `copies` where its copies do. This one list is what
/// sets them together (SetShared: WithFootprintRadius, the parameter table's entries) and what
/// Navigator::Create checks (it refuses copies that disagree, naming them).
struct SharedValue {
  using Field = double& (*)(NavigatorConfig&);
  const char* key;
  Field value;
  std::vector<std::pair<const char*, Field>> copies;
};

inline const std::vector<SharedValue>& SharedValues() {
  static const std::vector<SharedValue> kShared = {
      {"footprint_radius",
       [](NavigatorConfig& c) -> double& { return c.footprint_radius; },
       {{"mapping.global_map.inflation.robot_radius",
         [](NavigatorConfig& c) -> double& { return c.mapping.global_map.inflation.robot_radius; }},
        {"mapping.local_map.inflation.robot_radius",
         [](NavigatorConfig& c) -> double& { return c.mapping.local_map.inflation.robot_radius; }},
        {"local_planner.footprint_radius", [](NavigatorConfig& c) -> double& { return c.local_planner.footprint_radius; }},
        {"passing.decision.robot_radius", [](NavigatorConfig& c) -> double& { return c.passing.decision.robot_radius; }},
        {"passing.head_on.robot_radius", [](NavigatorConfig& c) -> double& { return c.passing.head_on.robot_radius; }},
        {"passing.stop.robot_radius", [](NavigatorConfig& c) -> double& { return c.passing.stop.robot_radius; }},
        {"passing.bounded.robot_radius", [](NavigatorConfig& c) -> double& { return c.passing.bounded.robot_radius; }}}},
      {"max_vel_x",
       [](NavigatorConfig& c) -> double& { return c.local_planner.max_vel_x; },
       {{"passing.decision.max_speed", [](NavigatorConfig& c) -> double& { return c.passing.decision.max_speed; }},
        {"passing.bounded.max_speed", [](NavigatorConfig& c) -> double& { return c.passing.bounded.max_speed; }}}},
      {"acc_lim_x",
       [](NavigatorConfig& c) -> double& { return c.local_planner.acc_lim_x; },
       {{"passing.decision.accel_limit", [](NavigatorConfig& c) -> double& { return c.passing.decision.accel_limit; }},
        {"passing.bounded.accel_limit", [](NavigatorConfig& c) -> double& { return c.passing.bounded.accel_limit; }}}},
      {"max_vel_theta",
       [](NavigatorConfig& c) -> double& { return c.local_planner.max_vel_theta; },
       {{"executive.max_vel_theta", [](NavigatorConfig& c) -> double& { return c.executive.max_vel_theta; }},
        {"passing.bounded.turn_rate", [](NavigatorConfig& c) -> double& { return c.passing.bounded.turn_rate; }}}},
      {"passing.reaction_time",
       [](NavigatorConfig& c) -> double& { return c.passing.stop.reaction_time; },
       {{"passing.evade.reaction_time", [](NavigatorConfig& c) -> double& { return c.passing.evade.reaction_time; }}}},
      {"passing.brake_decel",
       [](NavigatorConfig& c) -> double& { return c.passing.stop.brake_decel; },
       {{"passing.evade.accel", [](NavigatorConfig& c) -> double& { return c.passing.evade.accel; }}}},
  };
  return kShared;
}

/// The shared value named `key` (one of SharedValues()); nullptr for any other key.
inline const SharedValue* FindSharedValue(const std::string& key) {
  for (const SharedValue& s : SharedValues()) {
    if (key == s.key) return &s;
  }
  return nullptr;
}

/// Sets a shared value and all its copies to v.
inline void SetShared(const SharedValue& shared, NavigatorConfig& c, double v) {
  shared.value(c) = v;
  for (const auto& copy : shared.copies) copy.second(c) = v;
}

inline NavigatorConfig NavigatorConfig::WithFootprintRadius(double r) const {
  NavigatorConfig c = *this;
  SetShared(*FindSharedValue("footprint_radius"), c, r);
  return c;
}

}  // namespace bipednav::nav
