// Every parameter of the navigation stack in one place, with the defaults bipednav runs with.
// Each sub-config is documented next to the class it configures; this struct only fixes the
// stage rates, the localisation source and the few defaults that differ from the modules' own:
//   - the global map is inflated (robot radius) so that D* Lite never routes the robot through a
//     gap narrower than its footprint (doorways, forests); the paper's map is two-state, and the
//     inflation only adds costs around its occupied cells;
//   - RANSAC's inlier band is 8 cm (the simulated D430's far-range noise, see DefaultMapping);
//     two module defaults beyond the paper serve the same noise: the chosen RANSAC plane is
//     refit by least squares (ransac_ground_segmenter.hpp) and far depth ranges pass a 3x3
//     median (depth_median_filter.hpp); together they raise the global map's IoU against the
//     ground truth from 0.77 to 0.95 in paper sim 1 (tests/integration/mapping_in_sim_test.cpp);
//   - TEB walks like the paper's differential robot; setting nav.max_vel_y > 0 (the parameter
//     registry) switches it to omnidirectional, as teb_local_planner does for holonomic robots;
//   - TEB's goal tolerances are tight (the executive judges arrival with the scenario's);
//   - footprint_radius is the one robot footprint: the inflation layers, TEB and the passing
//     modules hold copies of it, set together by WithFootprintRadius, and the recovery's
//     free-space check uses it; Navigator::Create refuses copies that disagree (it overwrites
//     nothing). Likewise the passing decision's cruise speed and acceleration are TEB's max_vel_x
//     and acc_lim_x (the parameter table sets both);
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
  mapping::MapBuilderConfig mapping = DefaultMapping();
  localization::LocalizerConfig localizer;  // odometry filter, LOAM, moving-point margin
  planning::DStarLiteConfig global_planner;
  planning::PathSmootherConfig path_smoother;
  planning::TebConfig local_planner = DefaultTeb();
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

  // TEB's own goal check stays inside the executive's, which decides when the goal is reached.
  static planning::TebConfig DefaultTeb() {
    planning::TebConfig t;
    t.xy_goal_tolerance = 0.05;
    t.yaw_goal_tolerance = 0.05;
    return t;
  }

  static mapping::MapBuilderConfig DefaultMapping() {
    mapping::MapBuilderConfig m;
    // D430 depth noise grows as 0.0036 z^2 (3 cm at the 2.9 m crop): a 4 cm inlier band would
    // label a fifth of the far floor points obstacles. 8 cm keeps false marks rare and still
    // catches anything a biped could trip over.
    m.ground_segmentation.distance_threshold = 0.08;
    m.global_map.inflate = true;
    m.global_map.inflation.inflation_radius = 0.6;
    return m;
  }
};

}  // namespace bipednav::nav
