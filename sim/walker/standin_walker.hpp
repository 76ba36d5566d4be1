// The stand-in walker: a WalkingController that tracks body-frame velocity commands with
// Digit-like limits, a first-order response and acceleration limits, and animates a gait (sway,
// bob, stepping legs) so the sensors move as a real Digit's do. The base is moved kinematically
// and never falls.
//
// Response model per axis (vx, vy, wz), time constant tau:
//   dv/dt = clamp((clamp(v_cmd, limits) - v) / tau, -acc_lim, +acc_lim)
// The nominal planar pose integrates the body velocity exactly over each sub-step (constant
// twist); the reported 6-DoF base pose adds the gait offset (GaitAnimator) at base_height.
//
// Defaults, from Digit's published capabilities (walks up to ~1.5 m/s; navigation use ~0.5–1
// m/s; sidesteps slowly; turns in place): max_vel_x 1.0 m/s, backwards 0.5 m/s, lateral 0.3 m/s,
// yaw rate 1.0 rad/s, accelerations 0.8 m/s², 0.5 m/s², 1.5 rad/s², time constant 0.25 s.
#pragma once

#include "sim/controller/walking_controller.hpp"
#include "sim/walker/gait_animator.hpp"

namespace bipednav::sim {

struct StandInWalkerConfig {
  double max_vel_x = 1.0;            // m/s forward
  double max_vel_x_backwards = 0.5;  // m/s backward (positive number)
  double max_vel_y = 0.3;            // m/s sideways
  double max_vel_theta = 1.0;        // rad/s
  double acc_lim_x = 0.8;            // m/s²
  double acc_lim_y = 0.5;            // m/s²
  double acc_lim_theta = 1.5;        // rad/s²
  double time_constant = 0.25;       // s, first-order tracking response
  double base_height = 1.0;          // m, base frame above ground
  double max_substep = 0.005;        // s, integration sub-step
  GaitConfig gait;
};

class StandInWalker final : public WalkingController {
 public:
  static Result<StandInWalker> Create(const StandInWalkerConfig& config, const Pose2D& start, double start_time);

  std::string Name() const override { return "standin"; }
  void SetVelocityCommand(const Twist2D& command, double now) override;
  ControllerStatus Update(double now) override;
  BaseState State() const override;
  bool RequiresRealtime() const override { return false; }
  void Stop(double now) override { SetVelocityCommand(Twist2D{}, now); }

  /// The gait-free planar pose (the walker's "intended" path), world frame.
  Pose2D PlanarPose() const override { return pose_; }
  const GaitAnimator& Gait() const { return gait_; }
  const StandInWalkerConfig& config() const { return config_; }

 private:
  StandInWalker(const StandInWalkerConfig& config, GaitAnimator gait, const Pose2D& start, double t)
      : config_(config), gait_(gait), pose_(start), time_(t) {}
  void Integrate(double dt);

  StandInWalkerConfig config_;
  GaitAnimator gait_;
  Pose2D pose_;
  Twist2D velocity_;
  Twist2D command_;
  double time_ = 0.0;
};

}  // namespace bipednav::sim
