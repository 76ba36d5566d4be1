#include "sim/core/simulation.hpp"

#include <cmath>

#include "sim/core/sensor_parameters.hpp"
#include "sim/world/mujoco_messages.hpp"

namespace bipednav::sim {
namespace {

// Distinct, reproducible seeds per sensor from the scenario seed (splitmix64).
std::uint64_t SubSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

Eigen::Isometry3d SiteInBase(const mjModel* m, int site) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const double* p = m->site_pos + 3 * site;
  const double* q = m->site_quat + 4 * site;
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  t.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return t;
}

Result<std::unique_ptr<Simulation>> Simulation::Create(const Scenario& scenario, const SimulationConfig& config,
                                                       std::unique_ptr<WalkingController> controller) {
  if (!(config.step > 0.0 && config.step <= 0.05)) return MakeError("simulation step must be in (0, 0.05] s");
  if (!controller) return MakeError("simulation needs a walking controller");
  // The ranges a scenario file must meet hold for a config built in code too (one table).
  if (const auto valid = ValidateParameters(config.sensors); !valid) return MakeError(valid.error());
  std::unique_ptr<Simulation> sim(new Simulation());
  sim->config_ = config;
  auto world = World::Create(scenario, config.robot_mjcf);
  if (!world) return MakeError(world.error());
  sim->world_ = std::move(*world);
  sim->controller_ = std::move(controller);
  sim->time_ = sim->start_time_ = sim->controller_->State().stamp;
  const mjModel* m = sim->world_->model();
  const int base = mj_name2id(m, mjOBJ_BODY, "base");
  for (const char* name : {"lidar", "depth_front", "depth_rear"}) {
    const int site = mj_name2id(m, mjOBJ_SITE, name);
    if (site < 0 || m->site_bodyid[site] != base) {
      return MakeError(config.robot_mjcf + ": robot model needs a site '" + name + "' on body 'base'");
    }
  }
  auto caster = MakeRayCaster(config.sensors.ray_backend, *sim->world_, config.sensors.ray_threads);
  if (!caster) return MakeError(caster.error());
  sim->caster_ = std::move(*caster);
  sim->lidar_site_ = sim->world_->SiteId("lidar");
  sim->lidar_in_base_ = SiteInBase(m, sim->lidar_site_);
  const std::uint64_t seed = scenario.seed;
  if (config.sensors.lidar.enabled) {
    auto lidar = LidarSim::Create(config.sensors.lidar, sim->lidar_in_base_, SubSeed(seed, 0));
    if (!lidar) return MakeError(lidar.error());
    sim->lidar_.emplace(std::move(*lidar));
  }
  const std::pair<const char*, const DepthCameraConfig*> cams[] = {{"depth_front", &config.sensors.depth_front},
                                                                   {"depth_rear", &config.sensors.depth_rear}};
  std::uint64_t stream = 1;
  for (const auto& [name, cfg] : cams) {
    const int site = sim->world_->SiteId(name);
    if (!cfg->enabled) continue;
    auto cam = DepthCameraSim::Create(name, *cfg, SiteInBase(m, site), SubSeed(seed, stream++));
    if (!cam) return MakeError(cam.error());
    sim->cameras_.push_back(std::move(*cam));
    sim->camera_sites_.push_back(site);
  }
  // A real robot reports its own estimate: its motion is passed through without simulated errors.
  auto odometry = ProprioceptiveOdometrySim::Create(
      sim->controller_->ReportsOwnEstimate() ? ProprioceptiveOdometryConfig::NoiseFree() : config.sensors.odometry,
      SubSeed(seed, 3));
  if (!odometry) return MakeError(odometry.error());
  sim->odometry_.emplace(std::move(*odometry));
  sim->last_base_pose_ = sim->controller_->State().base_in_world;
  auto gait = GaitAnimator::Create(config.gait);
  if (!gait) return MakeError(gait.error());
  sim->gait_.emplace(*gait);
  sim->safety_ = std::make_unique<SafetyMonitor>(*sim->world_);
  sim->crowd_ = std::make_unique<PedestrianCrowd>(sim->world_->scenario(), scenario.seed, kRobotFootprintRadius);
  try {
    sim->PoseWorld(sim->time_);
  } catch (const MujocoError& e) {
    return MakeError(e.what());
  }
  sim->last_lidar_pose_ = sim->world_->SitePose(sim->lidar_site_);
  sim->social_ = std::make_unique<SocialMetricsMonitor>(sim->world_->scenario(), kRobotFootprintRadius);
  sim->SampleSafety(0.0);
  return sim;
}

Eigen::Vector2d Simulation::RobotPlanarVelocity() const {
  const double yaw = controller_->PlanarPose().yaw;
  const Twist2D& v = controller_->State().velocity;  // body frame
  return Eigen::Vector2d(std::cos(yaw) * v.vx - std::sin(yaw) * v.vy, std::sin(yaw) * v.vx + std::cos(yaw) * v.vy);
}

void Simulation::SampleSafety(double dt) {
  const Pose2D p = controller_->PlanarPose();
  const Eigen::Vector2d velocity = RobotPlanarVelocity();
  safety_->Sample(*world_, time_, p, velocity);
  social_->Sample(dt, Eigen::Vector2d(p.x, p.y), velocity, world_->obstacle_states());
}

void Simulation::PoseWorld(double t) {
  const BaseState state = controller_->State();
  const Pose2D planar = controller_->PlanarPose();
  crowd_->Advance(t, Eigen::Vector2d(planar.x, planar.y), RobotPlanarVelocity());
  world_->SetObstacleStates(crowd_->states(), t);
  world_->SetRobotPose(state.base_in_world, gait_->JointAngles());
  world_->Forward();
}

SensorOutput Simulation::Step(const Twist2D& command) {
  const double t0 = time_;
  const double t1 = start_time_ + static_cast<double>(++steps_) * config_.step;  // no drift from summing
  controller_->SetVelocityCommand(command, t0);
  controller_status_ = controller_->Update(t1);
  gait_->Advance(controller_->State().velocity, t1 - t0);
  PoseWorld(t1);
  time_ = t1;

  SensorOutput out;
  const Eigen::Isometry3d base_pose = controller_->State().base_in_world;
  out.odometry = odometry_->Measure(t0, last_base_pose_, t1, base_pose);
  last_base_pose_ = base_pose;
  const Eigen::Isometry3d lidar_pose = world_->SitePose(lidar_site_);
  if (lidar_) out.lidar = lidar_->Advance(t0, last_lidar_pose_, t1, lidar_pose, *caster_);
  last_lidar_pose_ = lidar_pose;
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    if (cameras_[i].Due(t1)) out.depth.push_back(cameras_[i].Capture(t1, world_->SitePose(camera_sites_[i]), *caster_));
  }
  SampleSafety(t1 - t0);
  for (auto& w : TakeMujocoWarnings()) warnings_.push_back(std::move(w));
  return out;
}

}  // namespace bipednav::sim
