#include "sim/run_record/run_recorder.hpp"

#include <cstdio>

#include "sim/record/foxglove_json.hpp"
#include "sim/record/nav_status.hpp"
#include "sim/record/scene_update.hpp"
#include "sim/run_record/run_scene.hpp"

namespace bipednav::sim {

using record::LogLevel;

bool RunRecorder::Gate::Due(double t) {
  if (next >= 0.0 && t + 1e-9 < next) return false;
  next = (next < 0.0 ? t : next) + period;
  while (next <= t + 1e-9) next += period;
  return true;
}

Result<std::unique_ptr<RunRecorder>> RunRecorder::Create(const RunRecorderConfig& c, const Scenario& scenario,
                                                         std::vector<record::MessageSink*> sinks) {
  for (const auto& [name, hz] : {std::pair<const char*, double>{"pose_rate_hz", c.pose_rate_hz},
                                 {"scene_rate_hz", c.scene_rate_hz}, {"slow_rate_hz", c.slow_rate_hz}}) {
    if (!(hz > 0.0 && hz <= 1000.0)) return MakeError(std::string("recorder: ") + name + " must be in (0, 1000] Hz");
  }
  if (c.lidar_every < 0) return MakeError("recorder: lidar_every must be >= 0 (0: no LiDAR clouds)");
  if (c.lidar_point_stride < 1) return MakeError("recorder: lidar_point_stride must be >= 1");
  std::unique_ptr<RunRecorder> r(new RunRecorder(c, scenario, std::move(sinks)));
  r->pose_gate_.period = 1.0 / c.pose_rate_hz;
  r->scene_gate_.period = 1.0 / c.scene_rate_hz;
  r->slow_gate_.period = 1.0 / c.slow_rate_hz;
  return r;
}

template <typename Encode>
void RunRecorder::Emit(RunChannel channel, double t, Encode&& encode) {
  const std::size_t ch = Index(channel);
  bool wanted = false;
  for (const record::MessageSink* s : sinks_) wanted |= s->Wants(ch);
  if (!wanted) return;
  const std::string payload = encode();
  const std::uint64_t ns = record::TimeNs(t);
  for (record::MessageSink* s : sinks_) {
    if (s->Wants(ch)) s->Publish(ch, ns, payload);
  }
}

void RunRecorder::Log(double t, LogLevel level, const std::string& text, const std::string& source) {
  Emit(RunChannel::kLog, t, [&] { return record::LogJson(t, level, text, source); });
}

void RunRecorder::OnStep(const StepView& v) {
  const double t = v.sim.time();
  for (const StageTiming& s : v.timings) timing_since_status_[s.stage] += s.ms;
  Events(v, t);
  Sensors(v, t);
  const mapping::MapBuilder& maps = v.navigator.maps();
  for (const StageTiming& s : v.timings) {
    if (s.stage == "global_costmap") {
      Emit(RunChannel::kGlobalMap, t, [&] { return record::GridJson(t, "odom", maps.global_map().grid(), 0.005); });
    } else if (s.stage == "local_costmap") {
      Emit(RunChannel::kLocalMap, t, [&] { return record::GridJson(t, "odom", maps.local_map().grid(), 0.01); });
    }
  }
  if (v.exec.planner_ran) {
    Emit(RunChannel::kGlobalPath, t, [&] { return record::SceneUpdateJson({GlobalPathEntity(v.navigator.executive().path(), t)}); });
  }
  if (v.exec.controller_ran) {
    Emit(RunChannel::kTrajectory, t, [&] { return record::SceneUpdateJson({TrajectoryEntity(v.navigator.local_plan(), t)}); });
  }
  const bool new_goal = v.goal_index != goal_index_;
  goal_index_ = v.goal_index;
  if (slow_gate_.Due(t) || new_goal) {
    Emit(RunChannel::kGoals, t, [&] { return record::SceneUpdateJson({GoalsEntity(scenario_, v.goal_index, t)}); });
    const nav::NavigatorConfig& nc = v.navigator.config();
    Emit(RunChannel::kRobot, t, [&] { return record::SceneUpdateJson(RobotEntities(nc.footprint_radius, v.navigator.EstimatedBase().translation().z(), t)); });
  }
  if (scene_gate_.Due(t)) {
    Emit(RunChannel::kObstacles, t, [&] { return record::SceneUpdateJson({ObstaclesEntity(scenario_, v.sim.world().obstacle_states(), t)}); });
    Emit(RunChannel::kMovers, t, [&] { return record::SceneUpdateJson({MoversEntity(maps.moving_obstacles(), t)}); });
  }
  if (pose_gate_.Due(t)) {
    Transforms(v, t);
    Status(v, t);
    for (record::MessageSink* s : sinks_) s->SetTime(record::TimeNs(t));
  }
}

void RunRecorder::Sensors(const StepView& v, double t) {
  if (v.sensors.lidar) {
    const bool take = config_.lidar_every > 0 && sweeps_ % config_.lidar_every == 0;
    ++sweeps_;
    if (take) {
      Emit(RunChannel::kLidar, t, [&] { return record::LidarCloudJson(*v.sensors.lidar, "lidar", config_.lidar_point_stride); });
    }
  }
  if (v.sensors.depth.empty()) return;
  for (const DepthCloud& d : v.sensors.depth) camera_in_base_[d.sensor_name] = d.sensor_to_base;
  if (!v.navigator.config().mapping.use_depth_cameras) return;
  const mapping::Observation& obs = v.navigator.maps().last_depth_observation();
  const double stamp = v.sensors.depth.front().stamp;
  Emit(RunChannel::kDepthObstacles, t, [&] { return record::PointCloudJson(stamp, "odom", obs.obstacles); });
  Emit(RunChannel::kDepthGround, t, [&] { return record::PointCloudJson(stamp, "odom", obs.free_points); });
}

void RunRecorder::Transforms(const StepView& v, double t) {
  Emit(RunChannel::kTransforms, t, [&] {
    std::vector<record::FrameTransform> tf;
    tf.push_back({t, "world", "odom", Eigen::Isometry3d::Identity()});  // odom is anchored at the start pose
    tf.push_back({t, "odom", "base_link", v.navigator.EstimatedBase()});
    tf.push_back({t, "world", "base_link_truth", v.sim.ControllerState().base_in_world});
    tf.push_back({t, "base_link", "lidar", v.sim.lidar_in_base()});
    for (const auto& [name, pose] : camera_in_base_) tf.push_back({t, "base_link", name, pose});
    return record::FrameTransformsJson(tf);
  });
  Emit(RunChannel::kEstimatedPose, t, [&] { return record::PoseInFrameJson(t, "odom", v.navigator.EstimatedBase()); });
  Emit(RunChannel::kTruePose, t, [&] { return record::PoseInFrameJson(t, "world", v.sim.ControllerState().base_in_world); });
}

void RunRecorder::Status(const StepView& v, double t) {
  Emit(RunChannel::kStatus, t, [&] {
    const BaseState truth = v.sim.ControllerState();
    const Pose2D estimate = v.navigator.EstimatedPose();
    record::NavStatus s;
    s.stamp = t;
    s.state = nav::ToString(v.exec.state);
    s.recovery_phase = nav::ToString(v.exec.recovery_phase);
    s.goal_index = v.goal_index;
    s.command = v.exec.command;
    s.measured = v.sensors.odometry.velocity;  // what the robot measured (proprioceptive odometry)
    s.clearance_m = v.sim.safety().current_clearance();
    s.min_clearance_m = v.sim.safety().min_clearance();
    s.localization_error_m = Distance(estimate, ToPose2D(truth.base_in_world));
    s.goal_distance_m = v.goal_index >= 0 ? Distance(estimate, v.navigator.executive().goal().pose) : 0.0;
    s.timing_ms = timing_since_status_;
    return record::NavStatusJson(s);
  });
  timing_since_status_.clear();
}

void RunRecorder::Events(const StepView& v, double t) {
  if (v.goal_index != goal_index_ && v.goal_index >= 0) {
    const Pose2D& g = scenario_.goals[static_cast<std::size_t>(v.goal_index)].pose;
    char text[96];
    std::snprintf(text, sizeof text, "goal %d/%zu: (%.2f, %.2f, %.2f)", v.goal_index + 1, scenario_.goals.size(), g.x, g.y, g.yaw);
    Log(t, LogLevel::kInfo, text, "run");
  }
  for (const nav::ExecutiveEvent& e : v.exec.events) {
    const LogLevel level = e.to == nav::ExecutiveState::kFailed       ? LogLevel::kError
                           : e.to == nav::ExecutiveState::kRecovering ? LogLevel::kWarning
                                                                      : LogLevel::kInfo;
    Log(e.time, level, std::string(nav::ToString(e.from)) + " -> " + nav::ToString(e.to) + ": " + e.reason, "executive");
  }
  const int replans = v.navigator.executive().counters().replans;
  if (replans > replans_) Log(t, LogLevel::kInfo, "replanned: the route changed (replan " + std::to_string(replans) + ")", "global_planner");
  replans_ = replans;
  const std::string& weak = v.navigator.last_sweep_report().weak_directions;
  if (weak != weak_directions_) {
    Log(t, weak.empty() ? LogLevel::kInfo : LogLevel::kWarning,
        weak.empty() ? "localisation: every planar direction constrained again" : "localisation: weakly constrained: " + weak + " (proprioception there)",
        "odometry");
    weak_directions_ = weak;
  }
  const int rejected = v.navigator.localizer().rejected_fixes();
  if (rejected > rejected_fixes_) {
    Log(t, LogLevel::kWarning, "LOAM fix rejected by the filter's gate (" + std::to_string(rejected) + " so far)", "odometry");
  }
  rejected_fixes_ = rejected;
  for (; sim_warnings_ < v.sim.warnings().size(); ++sim_warnings_) {
    Log(t, LogLevel::kWarning, "MuJoCo: " + v.sim.warnings()[sim_warnings_], "simulation");
  }
  if (v.sim.safety().collisions() > collisions_) Log(t, LogLevel::kError, "collision: the robot touched an obstacle or a wall", "safety");
  collisions_ = v.sim.safety().collisions();
}

}  // namespace bipednav::sim
