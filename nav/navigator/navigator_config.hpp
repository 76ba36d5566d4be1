// Every parameter of the navigation stack in one place, with the defaults bipednav runs with.
// Each sub-config is documented next to the class it configures; this struct only fixes the
// stage rates, the localisation source and the few defaults that differ from the modules' own:
//   - the global map is inflated (robot radius) so that D* Lite never routes the robot through a
//     gap narrower than its footprint (doorways, forests); the paper's map is two-state, and the
//     inflation only adds costs around its occupied cells;
//   - footprint_radius is applied to the inflation layers, TEB and the recovery's free-space check.
#pragma once

#include "nav/executive/executive_config.hpp"
#include "nav/mapping/map_builder.hpp"
#include "nav/odometry/lidar_odometry.hpp"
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
  mapping::MapBuilderConfig mapping = DefaultMapping();
  odometry::LidarOdometryConfig odometry;
  planning::DStarLiteConfig global_planner;
  planning::PathSmootherConfig path_smoother;
  planning::TebConfig local_planner;
  planning::CostGridObstacleConfig local_obstacles;
  ExecutiveConfig executive;

  static mapping::MapBuilderConfig DefaultMapping() {
    mapping::MapBuilderConfig m;
    m.global_map.inflate = true;
    m.global_map.inflation.inflation_radius = 0.6;
    return m;
  }
};

}  // namespace bipednav::nav
