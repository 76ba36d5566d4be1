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
//     modules hold copies of it, set together by WithFootprintRadius, and the recovery's
//     free-space check uses it; Navigator::Create refuses copies that disagree (it overwrites
//     nothing). Likewise the passing decision's cruise speed and acceleration and the
//     executive's turn rate are TEB's max_vel_x, acc_lim_x and max_vel_theta (the parameter
//     table sets both);
//   - localisation is proprioceptive odometry fused with degeneracy-aware LOAM
//     (nav/localization/localizer.hpp): the navigator never reads ground truth unless the
//     source is ground_truth.
#pragma once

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
  /// of it (both inflation layers, TEB, passing decision, head-on offset, stop in time).
  NavigatorConfig WithFootprintRadius(double r) const {
    NavigatorConfig c = *this;
    c.footprint_radius = r;
    c.mapping.global_map.inflation.robot_radius = r;
    c.mapping.local_map.inflation.robot_radius = r;
    c.local_planner.footprint_radius = r;
    c.passing.decision.robot_radius = r;
    c.passing.head_on.robot_radius = r;
    c.passing.stop.robot_radius = r;
    return c;
  }
};

}  // namespace bipednav::nav
