#include "nav/navigator/navigator_parameters.hpp"

namespace bipednav::nav {
namespace {

Parameter<NavigatorConfig> Localization() {
  using odometry::LocalizationSource;
  return ChoiceParameter<NavigatorConfig>(
      "localization", "where the pose comes from: odometry fused with LOAM (the paper) or the simulator's truth",
      std::vector<LocalizationSource>{LocalizationSource::kLoam, LocalizationSource::kGroundTruth},
      [](NavigatorConfig& c) -> auto& { return c.localization; });
}

// A value other modules hold a copy of (SharedValues: TEB's limits in the passing decision and the
// executive, stop in time's reaction time and braking in the evasion): one value, set in all
// (Navigator::Create refuses copies that disagree).
Parameter<NavigatorConfig> SharedLimit(const char* key, const char* unit, const char* meaning, double lo, double hi) {
  const SharedValue* shared = FindSharedValue(key);
  Parameter<NavigatorConfig> p = NumberParameter<NavigatorConfig>(key, unit, meaning, lo, hi, shared->value);
  p.set = [shared](NavigatorConfig& c, double v) { SetShared(*shared, c, v); };
  return p;
}

Parameter<NavigatorConfig> MaxVelX() {
  return SharedLimit("max_vel_x", "m/s", "TEB forward limit (also the cruise speed of time-aware passing)", 0.01, 2.0);
}

Parameter<NavigatorConfig> MaxVelTheta() {
  return SharedLimit("max_vel_theta", "rad/s", "TEB yaw-rate limit (also the executive's when it turns in place)", 0.01,
                     3.0);
}

Parameter<NavigatorConfig> AccLimX() {
  return SharedLimit("acc_lim_x", "m/s^2", "TEB acceleration limit (also counted on by time-aware passing)", 0.01, 5.0);
}

// TEB is omnidirectional exactly when a lateral speed is allowed (planning::DriveModeOf).
Parameter<NavigatorConfig> MaxVelY() {
  return NumberParameter<NavigatorConfig>("max_vel_y", "m/s", "TEB lateral limit; > 0 turns sidestepping on (walkers: at most 0.3)",
                                          0.0, 0.3, [](NavigatorConfig& c) -> auto& { return c.local_planner.max_vel_y; });
}

}  // namespace

const std::vector<Parameter<NavigatorConfig>>& NavigatorParameters() {
  static const std::vector<Parameter<NavigatorConfig>> kTable = {
      Localization(),
      MaxVelX(),
      NumberParameter<NavigatorConfig>("max_vel_x_backwards", "m/s", "TEB backward limit", 0.0, 1.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.max_vel_x_backwards; }),
      // Sidestepping as in teb_local_planner: max_vel_y > 0 makes the band omnidirectional (then
      // lower weight_kinematics_nh, e.g. 1). At most the walkers' lateral 0.3 m/s.
      MaxVelY(),
      NumberParameter<NavigatorConfig>("acc_lim_y", "m/s^2", "TEB lateral acceleration limit (walkers: at most 0.5)", 0.01, 0.5, [](NavigatorConfig& c) -> auto& { return c.local_planner.acc_lim_y; }),
      NumberParameter<NavigatorConfig>("weight_kinematics_nh", "", "TEB weight of the non-holonomic arc constraint (sidestepping: small, e.g. 1)", 0.0, 10000.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.weight_kinematics_nh; }),
      MaxVelTheta(),
      AccLimX(),
      NumberParameter<NavigatorConfig>("acc_lim_theta", "rad/s^2", "TEB angular acceleration limit", 0.01, 10.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.acc_lim_theta; }),
      NumberParameter<NavigatorConfig>("dynamic_feasibility_horizon", "s", "band time that tracked moving obstacles must leave clear", 0.0, 30.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.dynamic_feasibility_horizon; }),
      FlagParameter<NavigatorConfig>("time_aware_passing", "pass in front of / behind / yield to tracked movers by time to collision (false: spatial avoidance only)", [](NavigatorConfig& c) -> auto& { return c.passing.enabled; }),
      NumberParameter<NavigatorConfig>("passing.stand_off", "m", "gap kept between the footprint and a crossing pedestrian when passing behind or yielding", 0.0, 3.0, [](NavigatorConfig& c) -> auto& { return c.passing.decision.stand_off; }),
      NumberParameter<NavigatorConfig>("passing.ttc_threshold", "s", "conflicts with movers that begin later are not acted on yet", 0.5, 60.0, [](NavigatorConfig& c) -> auto& { return c.passing.decision.ttc_threshold; }),
      NumberParameter<NavigatorConfig>("passing.time_margin", "s", "lead by which the robot must have left a mover's track before it arrives, to pass in front", 0.0, 10.0, [](NavigatorConfig& c) -> auto& { return c.passing.decision.time_margin; }),
      NumberParameter<NavigatorConfig>("passing.hysteresis", "s", "band added to / taken from time_margin before a front/behind choice changes", 0.0, 10.0, [](NavigatorConfig& c) -> auto& { return c.passing.decision.hysteresis; }),
      FlagParameter<NavigatorConfig>("passing.bounded_crossing", "cross a pacer's wall-to-wall track from a lane beside it, behind the pacer, when a run through clears its to-and-fro walk (false: the stand-off rules alone)", [](NavigatorConfig& c) -> auto& { return c.passing.bounded_crossing; }),
      NumberParameter<NavigatorConfig>("passing.pacer_go_gap", "m", "gap the run through must keep from a pacer's predicted to-and-fro walk before the robot crosses its track (at least the 0.15 m it may shrink by once going)", 0.15, 2.0, [](NavigatorConfig& c) -> auto& { return c.passing.bounded.go_gap; }),
      NumberParameter<NavigatorConfig>("passing.social_margin", "m", "added to every tracked mover's radius for the local planner's obstacle terms, with time-aware passing", 0.0, 1.0, [](NavigatorConfig& c) -> auto& { return c.passing.decision.social_margin; }),
      NumberParameter<NavigatorConfig>("passing.head_on_clearance", "m", "gap between the footprint and a head-on mover's surface when the route is shifted to pass it", 0.0, 2.0, [](NavigatorConfig& c) -> auto& { return c.passing.head_on.clearance; }),
      NumberParameter<NavigatorConfig>("passing.min_gap", "m", "the robot slows so that it can stop this far from a tracked mover", 0.0, 2.0, [](NavigatorConfig& c) -> auto& { return c.passing.stop.min_gap; }),
      SharedLimit("passing.reaction_time", "s", "delay before a new command takes effect: before braking starts (stop in time), before an escape starts (evasion)", 0.0, 2.0),
      SharedLimit("passing.brake_decel", "m/s^2", "speed change counted on: braking (stop in time), an escape's acceleration (evasion)", 0.05, 5.0),
      FlagParameter<NavigatorConfig>("passing.evasion", "step out of the way of a walking mover whose track reaches the robot where it stands, when the command would not (false: stop in time is the last word)", [](NavigatorConfig& c) -> auto& { return c.passing.evasion; }),
      NumberParameter<NavigatorConfig>("passing.evasion_horizon", "s", "how far ahead the evasion predicts movers and escape commands", 0.5, 10.0, [](NavigatorConfig& c) -> auto& { return c.passing.evade.horizon; }),
      NumberParameter<NavigatorConfig>("global_map_mover_margin", "m", "margin around tracked movers kept out of the global map (negative: off)", -1.0, 2.0, [](NavigatorConfig& c) -> auto& { return c.mapping.global_map_mover_margin; }),
      NumberParameter<NavigatorConfig>("weight_dynamic_obstacle", "", "TEB weight of the moving-obstacle separation", 0.0, 10000.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.weight_dynamic_obstacle; }),
      NumberParameter<NavigatorConfig>("min_obstacle_dist", "m", "TEB minimum separation from obstacles (rho_min)", 0.0, 2.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.min_obstacle_dist; }),
      NumberParameter<NavigatorConfig>("inflation_dist", "m", "TEB soft obstacle buffer", 0.0, 3.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.inflation_dist; }),
      NumberParameter<NavigatorConfig>("dt_ref", "s", "TEB desired time step", 0.05, 2.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.dt_ref; }),
      NumberParameter<NavigatorConfig>("dt_hysteresis", "s", "TEB resize hysteresis", 0.01, 1.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.dt_hysteresis; }),
      NumberParameter<NavigatorConfig>("max_global_plan_lookahead_dist", "m", "global path followed by TEB", 0.5, 10.0, [](NavigatorConfig& c) -> auto& { return c.local_planner.max_global_plan_lookahead_dist; }),
      FlagParameter<NavigatorConfig>("enable_homotopy_class_planning", "TEB alternatives in distinct homotopy classes", [](NavigatorConfig& c) -> auto& { return c.local_planner.enable_homotopy_class_planning; }),
      IntegerParameter<NavigatorConfig>("max_number_classes", "", "TEB alternatives at most", 1, 10, [](NavigatorConfig& c) -> auto& { return c.local_planner.max_number_classes; }),
      IntegerParameter<NavigatorConfig>("no_inner_iterations", "", "TEB NLopt evaluations per outer iteration", 1, 1000, [](NavigatorConfig& c) -> auto& { return c.local_planner.no_inner_iterations; }),
      IntegerParameter<NavigatorConfig>("no_outer_iterations", "", "TEB outer iterations (resize between)", 1, 20, [](NavigatorConfig& c) -> auto& { return c.local_planner.no_outer_iterations; }),
      NumberParameter<NavigatorConfig>("inflation_radius", "m", "local costmap inflation radius", 0.0, 3.0, [](NavigatorConfig& c) -> auto& { return c.mapping.local_map.inflation.inflation_radius; }),
      NumberParameter<NavigatorConfig>("cost_scaling_factor", "1/m", "local costmap inflation decay", 0.01, 100.0, [](NavigatorConfig& c) -> auto& { return c.mapping.local_map.inflation.cost_scaling_factor; }),
      NumberParameter<NavigatorConfig>("global_inflation_radius", "m", "global costmap inflation radius", 0.0, 3.0, [](NavigatorConfig& c) -> auto& { return c.mapping.global_map.inflation.inflation_radius; }),
      FlagParameter<NavigatorConfig>("global_inflation", "inflate the global map (the paper's is two-state)", [](NavigatorConfig& c) -> auto& { return c.mapping.global_map.inflate; }),
      FlagParameter<NavigatorConfig>("use_lidar", "LiDAR obstacle points feed the maps too", [](NavigatorConfig& c) -> auto& { return c.mapping.use_lidar; }),
      FlagParameter<NavigatorConfig>("use_depth_cameras", "depth cameras feed the maps (paper)", [](NavigatorConfig& c) -> auto& { return c.mapping.use_depth_cameras; }),
      NumberParameter<NavigatorConfig>("ground_distance_threshold", "m", "RANSAC inlier band D_threshold", 0.005, 0.5, [](NavigatorConfig& c) -> auto& { return c.mapping.ground_segmentation.distance_threshold; }),
      NumberParameter<NavigatorConfig>("depth_max_range", "m", "depth range crop (paper 2.9)", 0.3, 10.0, [](NavigatorConfig& c) -> auto& { return c.mapping.depth_filter.max_range; }),
      NumberParameter<NavigatorConfig>("voxel_leaf_size", "m", "voxel grid leaf (0 disables)", 0.0, 1.0, [](NavigatorConfig& c) -> auto& { return c.mapping.depth_filter.voxel_leaf_size; }),
      IntegerParameter<NavigatorConfig>("depth_median_window", "px", "odd: median of far depth ranges over this window (1 disables)", 1, 9, [](NavigatorConfig& c) -> auto& { return c.mapping.depth_filter.median.window; }),
      NumberParameter<NavigatorConfig>("depth_median_min_range", "m", "nearer depth points skip the median", 0.0, 10.0, [](NavigatorConfig& c) -> auto& { return c.mapping.depth_filter.median.min_range; }),
      IntegerParameter<NavigatorConfig>("ground_refit_iterations", "", "least-squares refits of the RANSAC ground plane (0: the paper's plane)", 0, 20, [](NavigatorConfig& c) -> auto& { return c.mapping.ground_segmentation.refine_iterations; }),
      NumberParameter<NavigatorConfig>("global_map_frequency", "Hz", "global map updates (paper 2)", 0.1, 50.0, [](NavigatorConfig& c) -> auto& { return c.global_map_frequency; }),
      NumberParameter<NavigatorConfig>("local_map_frequency", "Hz", "local map updates (paper 10)", 0.1, 100.0, [](NavigatorConfig& c) -> auto& { return c.local_map_frequency; }),
      NumberParameter<NavigatorConfig>("planner_frequency", "Hz", "D* Lite replanning (paper 5)", 0.1, 50.0, [](NavigatorConfig& c) -> auto& { return c.executive.planner_frequency; }),
      NumberParameter<NavigatorConfig>("controller_frequency", "Hz", "TEB (paper 10)", 0.1, 100.0, [](NavigatorConfig& c) -> auto& { return c.executive.controller_frequency; }),
      NumberParameter<NavigatorConfig>("planner_patience", "s", "time without a valid plan before giving up", 0.1, 1000.0, [](NavigatorConfig& c) -> auto& { return c.executive.planner_patience; }),
      NumberParameter<NavigatorConfig>("controller_patience", "s", "time without a valid command before giving up", 0.1, 1000.0, [](NavigatorConfig& c) -> auto& { return c.executive.controller_patience; }),
      NumberParameter<NavigatorConfig>("approach_distance", "m", "nearer the goal the executive drives the free straight line itself (0: off)", 0.0, 5.0, [](NavigatorConfig& c) -> auto& { return c.executive.approach_distance; }),
      NumberParameter<NavigatorConfig>("approach_speed", "m/s", "speed of that straight final approach", 0.01, 1.0, [](NavigatorConfig& c) -> auto& { return c.executive.approach_speed; }),
      FlagParameter<NavigatorConfig>("recovery_enabled", "stop, back off and replan when blocked", [](NavigatorConfig& c) -> auto& { return c.executive.recovery_enabled; }),
      NumberParameter<NavigatorConfig>("recovery_backoff_speed", "m/s", "backing-off speed", 0.01, 1.0, [](NavigatorConfig& c) -> auto& { return c.executive.recovery_backoff_speed; }),
      NumberParameter<NavigatorConfig>("recovery_backoff_max_distance", "m", "backing-off distance at most", 0.0, 5.0, [](NavigatorConfig& c) -> auto& { return c.executive.recovery_backoff_max_distance; }),
      NumberParameter<NavigatorConfig>("goal_tolerance_fraction", "", "navigator aims within this share of the goal tolerances", 0.05, 1.0, [](NavigatorConfig& c) -> auto& { return c.goal_tolerance_fraction; }),
      NumberParameter<NavigatorConfig>("localizer.translation_noise", "m/sqrt(m walked)", "the filter's odometry position random walk", 0.001, 1.0, [](NavigatorConfig& c) -> auto& { return c.localizer.filter.translation_noise; }),
      NumberParameter<NavigatorConfig>("localizer.heading_noise_per_metre", "rad/sqrt(m walked)", "the filter's odometry heading random walk", 0.0001, 1.0, [](NavigatorConfig& c) -> auto& { return c.localizer.filter.heading_noise_per_metre; }),
      NumberParameter<NavigatorConfig>("localizer.heading_noise_per_radian", "rad/sqrt(rad turned)", "the filter's yaw-scale random walk", 0.0001, 1.0, [](NavigatorConfig& c) -> auto& { return c.localizer.filter.heading_noise_per_radian; }),
      NumberParameter<NavigatorConfig>("localizer.yaw_rate_bias_walk", "rad/s/sqrt(s)", "the filter's odometry yaw-rate bias random walk", 0.0, 0.1, [](NavigatorConfig& c) -> auto& { return c.localizer.filter.yaw_rate_bias_walk; }),
      NumberParameter<NavigatorConfig>("localizer.fix_min_stddev_xy", "m", "a LOAM fix is never trusted more than this", 0.001, 1.0, [](NavigatorConfig& c) -> auto& { return c.localizer.filter.fix_min_stddev_xy; }),
      NumberParameter<NavigatorConfig>("localizer.fix_min_stddev_yaw", "rad", "a LOAM fix's heading is never trusted more than this", 0.0001, 0.5, [](NavigatorConfig& c) -> auto& { return c.localizer.filter.fix_min_stddev_yaw; }),
      NumberParameter<NavigatorConfig>("localizer.fix_gate_stddevs", "", "normal quantile of the fix gate (3.09: p = 0.999)", 1.0, 10.0, [](NavigatorConfig& c) -> auto& { return c.localizer.filter.fix_gate_stddevs; }),
      NumberParameter<NavigatorConfig>("localizer.min_information", "", "LOAM: correspondences per m^2 a planar direction needs to count as constrained", 0.0, 10000.0, [](NavigatorConfig& c) -> auto& { return c.localizer.loam.registration.localizability.min_information; }),
      NumberParameter<NavigatorConfig>("localizer.residual_stddev", "m", "LOAM residual stddev turning the normal matrix into the fix's information", 0.001, 1.0, [](NavigatorConfig& c) -> auto& { return c.localizer.loam.residual_stddev; }),
      FlagParameter<NavigatorConfig>("localizer.use_edges", "LOAM: point-to-line correspondences for edge features", [](NavigatorConfig& c) -> auto& { return c.localizer.loam.matching.use_edges; }),
      FlagParameter<NavigatorConfig>("localizer.deferred_fixes", "LOAM matches a sweep beside the next one's simulation and its fix is fused (at its own time) when the next sweep completes; false: matched and fused at once", [](NavigatorConfig& c) -> auto& { return c.localizer.deferred_fixes; }),
      NumberParameter<NavigatorConfig>("localizer.mover_margin", "m", "margin around tracked movers whose LiDAR returns LOAM ignores", 0.0, 2.0, [](NavigatorConfig& c) -> auto& { return c.localizer.mover_margin; }),
  };
  return kTable;
}

Result<void> ValidateParameters(const NavigatorConfig& config) {
  return CheckParameters(NavigatorParameters(), config, "nav.");
}

}  // namespace bipednav::nav
