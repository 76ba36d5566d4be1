// The simulation loop on a fixed step of sim time: the walking controller moves the robot, the
// world poses obstacles from their schedules and the social-force pedestrians (pedestrian_crowd.hpp) and runs collision detection, the sensors fire at
// their rates (the LiDAR continuously over its sweep, the depth cameras per frame), and the safety
// monitor samples the result. The same scenario, seed and commands give bit-identical sensor data.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nav/common/sensor_data.hpp"
#include "sim/controller/walking_controller.hpp"
#include "sim/pedestrians/pedestrian_crowd.hpp"
#include "sim/safety/safety_monitor.hpp"
#include "sim/safety/social_metrics.hpp"
#include "sim/sensors/depth_camera_sim.hpp"
#include "sim/sensors/lidar_sim.hpp"
#include "sim/sensors/proprioceptive_odometry_sim.hpp"
#include "sim/sensors/ray_caster_factory.hpp"
#include "sim/walker/gait_animator.hpp"
#include "sim/world/world.hpp"

namespace bipednav::sim {

struct SensorSuiteConfig {
  LidarConfig lidar;
  DepthCameraConfig depth_front;
  DepthCameraConfig depth_rear;
  ProprioceptiveOdometryConfig odometry;  // ignored (noise-free) for a controller that reports its own estimate
  RayBackend ray_backend = RayBackend::kEmbree;
  int ray_threads = 0;  // <= 0: all cores
};

struct SimulationConfig {
  double step = 0.005;          // s, fixed sim step
  std::string robot_mjcf = "models/digit.xml";
  SensorSuiteConfig sensors;
  GaitConfig gait;              // leg animation (visual); match the stand-in's for consistency
};

/// What the sensors produced during one step.
struct SensorOutput {
  ProprioceptiveOdometry odometry;  // every step
  std::optional<LidarSweep> lidar;
  std::vector<DepthCloud> depth;
};

class Simulation {
 public:
  static Result<std::unique_ptr<Simulation>> Create(const Scenario& scenario, const SimulationConfig& config,
                                                    std::unique_ptr<WalkingController> controller);

  double time() const { return time_; }
  double step_size() const { return config_.step; }
  /// Advances one step with this body-frame velocity command.
  SensorOutput Step(const Twist2D& command);

  /// The base state the walking controller reports: the simulator's truth for the stand-in
  /// walker (metrics, `--localization ground_truth`), the robot's own estimate for Digit.
  BaseState ControllerState() const { return controller_->State(); }
  const ControllerStatus& controller_status() const { return controller_status_; }
  WalkingController& controller() { return *controller_; }
  const SafetyMonitor& safety() const { return *safety_; }
  /// Distances, time to collision and proxemic times around the pedestrians.
  const PedestrianMetrics& pedestrian_metrics() const { return social_->metrics(); }
  const World& world() const { return *world_; }
  /// MuJoCo warnings raised so far (global handler and data counters).
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Sensor poses in the base frame, from the MJCF sites.
  const Eigen::Isometry3d& lidar_in_base() const { return lidar_in_base_; }

 private:
  Simulation() = default;
  void PoseWorld(double t);
  void SampleSafety(double dt);
  Eigen::Vector2d RobotPlanarVelocity() const;  // world frame, m/s  // safety and social monitors, at time_ after PoseWorld

  SimulationConfig config_;
  std::unique_ptr<World> world_;
  std::unique_ptr<WalkingController> controller_;
  std::unique_ptr<RayCaster> caster_;  // sensors.ray_backend (ray_caster_factory.hpp)
  std::optional<LidarSim> lidar_;
  std::optional<ProprioceptiveOdometrySim> odometry_;
  std::vector<DepthCameraSim> cameras_;
  std::vector<int> camera_sites_;
  std::optional<GaitAnimator> gait_;
  std::unique_ptr<SafetyMonitor> safety_;
  std::unique_ptr<SocialMetricsMonitor> social_;
  std::unique_ptr<PedestrianCrowd> crowd_;  // obstacle states: schedules and social-force pedestrians
  ControllerStatus controller_status_;
  std::vector<std::string> warnings_;
  Eigen::Isometry3d lidar_in_base_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_lidar_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_base_pose_ = Eigen::Isometry3d::Identity();
  int lidar_site_ = -1;
  double time_ = 0.0;
  double start_time_ = 0.0;
  long steps_ = 0;
};

/// Sensor pose in the base frame from a site on the base body.
Eigen::Isometry3d SiteInBase(const mjModel* model, int site);

}  // namespace bipednav::sim
