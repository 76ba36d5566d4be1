#include "tools/cli/parameters.hpp"

#include <algorithm>
#include <functional>
#include <sstream>
#include <vector>

#include "sim/input/bounded_yaml.hpp"
#include "sim/input/yaml_reader.hpp"

namespace bipednav::cli {
namespace {

using sim::yaml::Diagnostics;
using sim::yaml::Field;

enum class Kind { kNumber, kInteger, kBool, kText };

struct Parameter {
  const char* key;   // "nav.max_vel_x"
  Kind kind;
  const char* help;  // unit and meaning
  std::function<std::string(const sim::RunOptions&)> get;
  /// Reads the value into the options; problems go to `diag` (naming the key and line).
  std::function<void(const Field&, Diagnostics&, sim::RunOptions&)> set;
};

std::string Show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Parameter Number(const char* key, const char* help, std::function<double&(sim::RunOptions&)> field, double lo, double hi) {
  return Parameter{key, Kind::kNumber, help,
                   [field](const sim::RunOptions& o) { return Show(field(const_cast<sim::RunOptions&>(o))); },
                   [field, lo, hi](const Field& f, Diagnostics& diag, sim::RunOptions& o) {
                     if (const auto v = sim::yaml::ReadNumberIn(f, lo, hi, "", diag)) field(o) = *v;
                   }};
}

Parameter Integer(const char* key, const char* help, std::function<int&(sim::RunOptions&)> field, int lo, int hi) {
  return Parameter{key, Kind::kInteger, help,
                   [field](const sim::RunOptions& o) { return std::to_string(field(const_cast<sim::RunOptions&>(o))); },
                   [field, lo, hi](const Field& f, Diagnostics& diag, sim::RunOptions& o) {
                     if (const auto v = sim::yaml::ReadInteger(f, lo, hi, diag)) field(o) = static_cast<int>(*v);
                   }};
}

Parameter Flag(const char* key, const char* help, std::function<bool&(sim::RunOptions&)> field) {
  return Parameter{key, Kind::kBool, help,
                   [field](const sim::RunOptions& o) { return field(const_cast<sim::RunOptions&>(o)) ? "true" : "false"; },
                   [field](const Field& f, Diagnostics& diag, sim::RunOptions& o) {
                     if (const auto v = sim::yaml::ReadBool(f, diag)) field(o) = *v;
                   }};
}

#define F(expr) [](sim::RunOptions& o) -> auto& { return o.expr; }

const std::vector<Parameter>& Registry() {
  static const std::vector<Parameter> kParameters = {
      Parameter{"nav.localization", Kind::kText, "loam (paper) | ground_truth",
                [](const sim::RunOptions& o) { return std::string(odometry::ToString(o.nav.localization)); },
                [](const Field& f, Diagnostics& diag, sim::RunOptions& o) {
                  static const std::vector<std::string> kChoices = {"loam", "ground_truth"};
                  if (const auto i = sim::yaml::ReadChoice(f, kChoices, diag)) {
                    o.nav.localization = *odometry::ParseLocalizationSource(kChoices[*i]);
                  }
                }},
      Number("nav.max_vel_x", "m/s, TEB forward limit", F(nav.local_planner.max_vel_x), 0.01, 2.0),
      Number("nav.max_vel_x_backwards", "m/s, TEB backward limit", F(nav.local_planner.max_vel_x_backwards), 0.0, 1.0),
      // Sidestepping as in teb_local_planner: max_vel_y > 0 makes the band omnidirectional
      // (then lower weight_kinematics_nh, e.g. 1). Limited to the walkers' lateral 0.3 m/s.
      Parameter{"nav.max_vel_y", Kind::kNumber, "m/s, TEB lateral limit; > 0 turns sidestepping on (walkers: at most 0.3)",
                [](const sim::RunOptions& o) { return Show(o.nav.local_planner.max_vel_y); },
                [](const Field& f, Diagnostics& diag, sim::RunOptions& o) {
                  if (const auto v = sim::yaml::ReadNumberIn(f, 0.0, 0.3, "", diag)) {
                    o.nav.local_planner.max_vel_y = *v;
                    o.nav.local_planner.drive_mode = *v > 0.0 ? planning::DriveMode::kOmnidirectional
                                                              : planning::DriveMode::kDifferential;
                  }
                }},
      Number("nav.acc_lim_y", "m/s^2, TEB lateral acceleration limit (walkers: at most 0.5)", F(nav.local_planner.acc_lim_y), 0.01, 0.5),
      Number("nav.weight_kinematics_nh", "TEB weight of the non-holonomic arc constraint (sidestepping: small, e.g. 1)", F(nav.local_planner.weight_kinematics_nh), 0.0, 10000.0),
      Number("nav.max_vel_theta", "rad/s, TEB yaw-rate limit", F(nav.local_planner.max_vel_theta), 0.01, 3.0),
      Number("nav.acc_lim_x", "m/s^2, TEB acceleration limit", F(nav.local_planner.acc_lim_x), 0.01, 5.0),
      Number("nav.acc_lim_theta", "rad/s^2, TEB angular acceleration limit", F(nav.local_planner.acc_lim_theta), 0.01, 10.0),
      Number("nav.dynamic_feasibility_horizon", "s of band time tracked moving obstacles must leave clear", F(nav.local_planner.dynamic_feasibility_horizon), 0.0, 30.0),
      Flag("nav.time_aware_passing", "pass in front of / behind / yield to tracked movers by time to collision (false: spatial avoidance only)", F(nav.passing.enabled)),
      Number("nav.passing.stand_off", "m kept between the footprint and a crossing pedestrian when passing behind or yielding", F(nav.passing.decision.stand_off), 0.0, 3.0),
      Number("nav.passing.ttc_threshold", "s; conflicts with movers that begin later are not acted on yet", F(nav.passing.decision.ttc_threshold), 0.5, 60.0),
      Number("nav.passing.time_margin", "s the robot must have left a mover's track before the mover arrives to pass in front", F(nav.passing.decision.time_margin), 0.0, 10.0),
      Number("nav.passing.hysteresis", "s added to / taken from time_margin before a front/behind choice changes", F(nav.passing.decision.hysteresis), 0.0, 10.0),
      Number("nav.passing.head_on_clearance", "m between the footprint and a head-on mover's surface when the route is shifted to pass it", F(nav.passing.head_on.clearance), 0.0, 2.0),
      Number("nav.passing.min_gap", "m; the robot slows so that it can stop this far from a tracked mover", F(nav.passing.stop.min_gap), 0.0, 2.0),
      Number("nav.passing.reaction_time", "s before braking starts, counted by the stop-in-time limit", F(nav.passing.stop.reaction_time), 0.0, 2.0),
      Number("nav.passing.brake_decel", "m/s^2 of braking counted on by the stop-in-time limit", F(nav.passing.stop.brake_decel), 0.05, 5.0),
      Number("nav.global_map_mover_margin", "m around tracked movers kept out of the global map (negative: off)", F(nav.mapping.global_map_mover_margin), -1.0, 2.0),
      Number("nav.weight_dynamic_obstacle", "TEB weight of the moving-obstacle separation", F(nav.local_planner.weight_dynamic_obstacle), 0.0, 10000.0),
      Number("nav.min_obstacle_dist", "m, TEB minimum separation from obstacles (rho_min)", F(nav.local_planner.min_obstacle_dist), 0.0, 2.0),
      Number("nav.inflation_dist", "m, TEB soft obstacle buffer", F(nav.local_planner.inflation_dist), 0.0, 3.0),
      Number("nav.dt_ref", "s, TEB desired time step", F(nav.local_planner.dt_ref), 0.05, 2.0),
      Number("nav.dt_hysteresis", "s, TEB resize hysteresis", F(nav.local_planner.dt_hysteresis), 0.01, 1.0),
      Number("nav.max_global_plan_lookahead_dist", "m, global path followed by TEB", F(nav.local_planner.max_global_plan_lookahead_dist), 0.5, 10.0),
      Flag("nav.enable_homotopy_class_planning", "TEB alternatives in distinct homotopy classes", F(nav.local_planner.enable_homotopy_class_planning)),
      Integer("nav.max_number_classes", "TEB alternatives at most", F(nav.local_planner.max_number_classes), 1, 10),
      Integer("nav.no_inner_iterations", "TEB NLopt evaluations per outer iteration", F(nav.local_planner.no_inner_iterations), 1, 1000),
      Integer("nav.no_outer_iterations", "TEB outer iterations (resize between)", F(nav.local_planner.no_outer_iterations), 1, 20),
      Number("nav.inflation_radius", "m, local costmap inflation radius", F(nav.mapping.local_map.inflation.inflation_radius), 0.0, 3.0),
      Number("nav.cost_scaling_factor", "1/m, local costmap inflation decay", F(nav.mapping.local_map.inflation.cost_scaling_factor), 0.01, 100.0),
      Number("nav.global_inflation_radius", "m, global costmap inflation radius", F(nav.mapping.global_map.inflation.inflation_radius), 0.0, 3.0),
      Flag("nav.global_inflation", "inflate the global map (the paper's is two-state)", F(nav.mapping.global_map.inflate)),
      Flag("nav.use_lidar", "LiDAR obstacle points feed the maps too", F(nav.mapping.use_lidar)),
      Flag("nav.use_depth_cameras", "depth cameras feed the maps (paper)", F(nav.mapping.use_depth_cameras)),
      Number("nav.ground_distance_threshold", "m, RANSAC inlier band D_threshold", F(nav.mapping.ground_segmentation.distance_threshold), 0.005, 0.5),
      Number("nav.depth_max_range", "m, depth range crop (paper 2.9)", F(nav.mapping.depth_filter.max_range), 0.3, 10.0),
      Number("nav.voxel_leaf_size", "m, voxel grid leaf (0 disables)", F(nav.mapping.depth_filter.voxel_leaf_size), 0.0, 1.0),
      Integer("nav.depth_median_window", "px, odd: median of far depth ranges over this window (1 disables)", F(nav.mapping.depth_filter.median.window), 1, 9),
      Number("nav.depth_median_min_range", "m, nearer depth points skip the median", F(nav.mapping.depth_filter.median.min_range), 0.0, 10.0),
      Integer("nav.ground_refit_iterations", "least-squares refits of the RANSAC ground plane (0: the paper's plane)", F(nav.mapping.ground_segmentation.refine_iterations), 0, 20),
      Number("nav.global_map_frequency", "Hz, global map updates (paper 2)", F(nav.global_map_frequency), 0.1, 50.0),
      Number("nav.local_map_frequency", "Hz, local map updates (paper 10)", F(nav.local_map_frequency), 0.1, 100.0),
      Number("nav.planner_frequency", "Hz, D* Lite replanning (paper 5)", F(nav.executive.planner_frequency), 0.1, 50.0),
      Number("nav.controller_frequency", "Hz, TEB (paper 10)", F(nav.executive.controller_frequency), 0.1, 100.0),
      Number("nav.planner_patience", "s without a valid plan before giving up", F(nav.executive.planner_patience), 0.1, 1000.0),
      Number("nav.controller_patience", "s without a valid command before giving up", F(nav.executive.controller_patience), 0.1, 1000.0),
      Number("nav.approach_distance", "m; nearer the goal the executive drives the free straight line itself (0: off)", F(nav.executive.approach_distance), 0.0, 5.0),
      Number("nav.approach_speed", "m/s of that straight final approach", F(nav.executive.approach_speed), 0.01, 1.0),
      Flag("nav.recovery_enabled", "stop, back off and replan when blocked", F(nav.executive.recovery_enabled)),
      Number("nav.recovery_backoff_speed", "m/s, backing-off speed", F(nav.executive.recovery_backoff_speed), 0.01, 1.0),
      Number("nav.recovery_backoff_max_distance", "m, backing-off distance at most", F(nav.executive.recovery_backoff_max_distance), 0.0, 5.0),
      Number("nav.goal_tolerance_fraction", "navigator aims within this share of the goal tolerances", F(nav.goal_tolerance_fraction), 0.05, 1.0),
      Number("nav.localizer.translation_noise", "m/sqrt(m walked), the filter's odometry position random walk", F(nav.localizer.filter.translation_noise), 0.001, 1.0),
      Number("nav.localizer.heading_noise_per_metre", "rad/sqrt(m walked), the filter's odometry heading random walk", F(nav.localizer.filter.heading_noise_per_metre), 0.0001, 1.0),
      Number("nav.localizer.heading_noise_per_radian", "rad/sqrt(rad turned), the filter's yaw-scale random walk", F(nav.localizer.filter.heading_noise_per_radian), 0.0001, 1.0),
      Number("nav.localizer.yaw_rate_bias_walk", "rad/s/sqrt(s), the filter's odometry yaw-rate bias random walk", F(nav.localizer.filter.yaw_rate_bias_walk), 0.0, 0.1),
      Number("nav.localizer.fix_min_stddev_xy", "m, a LOAM fix is never trusted more than this", F(nav.localizer.filter.fix_min_stddev_xy), 0.001, 1.0),
      Number("nav.localizer.fix_min_stddev_yaw", "rad, the same for heading", F(nav.localizer.filter.fix_min_stddev_yaw), 0.0001, 0.5),
      Number("nav.localizer.fix_gate_stddevs", "normal quantile of the fix gate (3.09: p = 0.999)", F(nav.localizer.filter.fix_gate_stddevs), 1.0, 10.0),
      Number("nav.localizer.min_information", "LOAM: correspondences per m^2 a planar direction needs to count as constrained", F(nav.localizer.loam.registration.localizability.min_information), 0.0, 10000.0),
      Number("nav.localizer.residual_stddev", "m, LOAM residual stddev turning the normal matrix into the fix's information", F(nav.localizer.loam.residual_stddev), 0.001, 1.0),
      Flag("nav.localizer.use_edges", "LOAM: point-to-line correspondences for edge features", F(nav.localizer.loam.matching.use_edges)),
      Number("nav.localizer.mover_margin", "m around tracked movers whose LiDAR returns LOAM ignores", F(nav.localizer.mover_margin), 0.0, 2.0),
      Parameter{"sensors.ray_backend", Kind::kText,
                "embree (BVH, exact primitives; default) | culled (sphere culling + mju_rayGeom) | mujoco (mj_ray per ray)",
                [](const sim::RunOptions& o) { return std::string(sim::ToString(o.simulation.sensors.ray_backend)); },
                [](const Field& f, Diagnostics& diag, sim::RunOptions& o) {
                  static const std::vector<std::string> kChoices = {"embree", "culled", "mujoco"};
                  if (const auto i = sim::yaml::ReadChoice(f, kChoices, diag)) {
                    o.simulation.sensors.ray_backend = *sim::ParseRayBackend(kChoices[*i]);
                  }
                }},
      Flag("sensors.lidar.enabled", "simulate the VLP-16", F(simulation.sensors.lidar.enabled)),
      Number("sensors.lidar.azimuth_resolution_deg", "deg between columns (0.2: 1800 per sweep)", F(simulation.sensors.lidar.azimuth_resolution_deg), 0.05, 30.0),
      Number("sensors.lidar.rate_hz", "sweeps per second", F(simulation.sensors.lidar.rate_hz), 1.0, 50.0),
      Number("sensors.lidar.range_noise_stddev", "m, range noise", F(simulation.sensors.lidar.range_noise_stddev), 0.0, 0.5),
      Number("sensors.lidar.max_range", "m", F(simulation.sensors.lidar.max_range), 1.0, 200.0),
      Flag("sensors.depth.enabled", "simulate both D430s", F(simulation.sensors.depth_front.enabled)),
      // At most the D430's largest depth mode (1280 x 720, 90 fps): beyond it a run only crawls.
      Integer("sensors.depth.width", "px (native 848, at most 1280)", F(simulation.sensors.depth_front.width), 2, 1280),
      Integer("sensors.depth.height", "px (native 480, at most 720)", F(simulation.sensors.depth_front.height), 2, 720),
      Number("sensors.depth.rate_hz", "frames per second (native 30, at most 90)", F(simulation.sensors.depth_front.rate_hz), 0.5, 90.0),
      Number("sensors.depth.depth_noise_coeff", "1/m, noise stddev = coeff * depth^2", F(simulation.sensors.depth_front.depth_noise_coeff), 0.0, 0.5),
      Number("sensors.depth.max_range", "m", F(simulation.sensors.depth_front.max_range), 0.5, 50.0),
      Number("sensors.odometry.scale_error_stddev", "per-run factor error of vx and vy, 1 sigma", F(simulation.sensors.odometry.scale_error_stddev), 0.0, 0.49),
      Number("sensors.odometry.yaw_scale_error_stddev", "per-run factor error of the yaw rate, 1 sigma", F(simulation.sensors.odometry.yaw_scale_error_stddev), 0.0, 0.49),
      Number("sensors.odometry.velocity_noise_stddev", "m/s, white noise per reading (vx, vy)", F(simulation.sensors.odometry.velocity_noise_stddev), 0.0, 2.0),
      Number("sensors.odometry.yaw_rate_noise_stddev", "rad/s, white noise per reading", F(simulation.sensors.odometry.yaw_rate_noise_stddev), 0.0, 2.0),
      Number("sensors.odometry.yaw_rate_bias_stddev", "rad/s, stationary 1 sigma of the yaw-rate bias", F(simulation.sensors.odometry.yaw_rate_bias_stddev), 0.0, 0.5),
      Number("sensors.odometry.yaw_rate_bias_time_constant", "s, of the bias's Gauss-Markov process", F(simulation.sensors.odometry.yaw_rate_bias_time_constant), 0.1, 1e6),
      Number("sensors.odometry.slip_rate", "foot slips per second while walking", F(simulation.sensors.odometry.slip_rate), 0.0, 100.0),
      Number("sensors.odometry.slip_stddev", "m per axis, displacement error of one slip", F(simulation.sensors.odometry.slip_stddev), 0.0, 1.0),
      Number("sensors.odometry.slip_yaw_stddev", "rad, heading error of one slip", F(simulation.sensors.odometry.slip_yaw_stddev), 0.0, 1.0),
      Number("sensors.odometry.slip_duration", "s over which a slip's error accrues", F(simulation.sensors.odometry.slip_duration), 0.005, 10.0),
      Number("sensors.odometry.attitude_noise_stddev", "rad, roll and pitch noise", F(simulation.sensors.odometry.attitude_noise_stddev), 0.0, 0.5),
      Number("sensors.odometry.height_noise_stddev", "m, base height noise", F(simulation.sensors.odometry.height_noise_stddev), 0.0, 0.5),
  };
  return kParameters;
}

#undef F

/// True when some parameter's key starts with `prefix.` (a section such as "sensors.lidar").
bool IsSection(const std::string& prefix) {
  const auto& all = Registry();
  return std::any_of(all.begin(), all.end(), [&](const Parameter& p) {
    return std::string(p.key).rfind(prefix + ".", 0) == 0;
  });
}

/// Sets the parameter `key` from `value`; an unknown key is reported at the value.
void SetParameter(const std::string& key, const Field& value, Diagnostics& diag, sim::RunOptions& o) {
  const auto& all = Registry();
  const auto found = std::find_if(all.begin(), all.end(), [&](const Parameter& p) { return key == p.key; });
  if (found == all.end()) {
    diag.Add(value.line, value.path,
             IsSection(key) ? "expected a map of parameters, got " + sim::yaml::Describe(value.node)
                            : "unknown parameter (bipednav config lists them)");
    return;
  }
  found->set(value, diag, o);
}

/// Applies every leaf of a section map; nested maps extend the key ("sensors.lidar.rate_hz").
/// Depth is bounded by the YAML limits the scenario was loaded under.
void ApplySection(const Field& section, Diagnostics& diag, sim::RunOptions& o) {
  for (const auto& entry : sim::yaml::ReadEntries(section, diag)) {
    const Field& field = entry.second;
    if (field.node.IsMap() && IsSection(field.path)) {
      ApplySection(field, diag, o);
      continue;
    }
    SetParameter(field.path, field, diag, o);
  }
}

// One depth setting serves both cameras.
void SyncRearDepthCamera(sim::RunOptions& options) {
  const bool enabled = options.simulation.sensors.depth_front.enabled;
  options.simulation.sensors.depth_rear = options.simulation.sensors.depth_front;
  options.simulation.sensors.depth_rear.enabled = enabled;
}

}  // namespace

void ApplyParameter(const std::string& key, const Field& value, Diagnostics& diag, sim::RunOptions& options) {
  SetParameter(key, value, diag, options);
  SyncRearDepthCamera(options);
}

Result<bool> ApplySetOptions(const std::vector<std::string>& sets, sim::RunOptions& options) {
  Diagnostics diag("--set");
  for (const std::string& item : sets) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      diag.Add(0, "", "expected KEY=VALUE, e.g. --set nav.max_vel_x=0.4, got " + sim::yaml::Quote(item));
      continue;
    }
    const std::string key = item.substr(0, eq);
    // The value is YAML text from the user: loaded under the same limits as a scenario file.
    auto value = sim::input::LoadBoundedYaml(item.substr(eq + 1), "--set " + sim::yaml::Shorten(key));
    if (!value) {
      diag.AddRaw(value.error());
      continue;
    }
    const Field field{*value, sim::yaml::Shorten(key), 0};
    if (!value->IsScalar()) {
      diag.Add(0, field.path, "expected one number, word or true/false, got " + sim::yaml::Describe(*value));
      continue;
    }
    ApplyParameter(key, field, diag, options);
  }
  if (diag.empty()) return true;
  return MakeError(diag.Joined());
}

Result<bool> ApplyParameterOverrides(const YAML::Node& nav, const YAML::Node& sensors, const std::string& source,
                                     sim::RunOptions& options) {
  Diagnostics diag(source);
  for (const auto& [name, node] : {std::pair<const char*, const YAML::Node&>{"nav", nav}, {"sensors", sensors}}) {
    if (node && node.IsMap()) ApplySection(Field{node, name, sim::yaml::LineOf(node)}, diag, options);
  }
  SyncRearDepthCamera(options);
  if (diag.empty()) return true;
  return MakeError(diag.Joined());
}

std::string FormatParameters(const sim::RunOptions& options) {
  std::ostringstream out;
  std::string section;
  std::string subsection;
  for (const Parameter& p : Registry()) {
    const std::string key = p.key;
    const std::size_t dot = key.find('.');
    const std::string top = key.substr(0, dot);
    std::string rest = key.substr(dot + 1);
    if (top != section) {
      out << top << ":\n";
      section = top;
      subsection.clear();
    }
    std::string indent = "  ";
    const std::size_t dot2 = rest.find('.');
    if (dot2 != std::string::npos) {
      const std::string sub = rest.substr(0, dot2);
      if (sub != subsection) {
        out << "  " << sub << ":\n";
        subsection = sub;
      }
      rest = rest.substr(dot2 + 1);
      indent = "    ";
    }
    out << indent << rest << ": " << p.get(options) << "  # " << p.help << "\n";
  }
  return out.str();
}

}  // namespace bipednav::cli
