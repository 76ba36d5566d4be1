// Kinematic gait animation for the stand-in walker: a stride phase that advances at a cadence
// following walking speed, the base sway/bob/roll a walking biped shows, and leg joint angles for
// rendering. Purely kinematic (no dynamics, never falls).
//
// Phase phi in [0, 2*pi) covers one full stride (a left and a right step). Sway is lateral in the
// base frame, y_s = sway_amplitude * sin(phi); bob is vertical, z_b = -bob_amplitude * cos(2 phi)
// (twice per stride); roll = roll_amplitude * sin(phi). Over a whole stride at constant speed the
// sway averages to zero.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"

namespace bipednav::sim {

struct GaitConfig {
  double step_frequency_standing = 1.4;   // strides/s when stepping in place (Digit marches in place)
  double step_frequency_per_speed = 0.6;  // extra strides/s per m/s of walking speed
  double sway_amplitude = 0.03;           // m, lateral base sway
  double bob_amplitude = 0.01;            // m, vertical base bob
  double roll_amplitude = 0.02;           // rad, base roll with the sway
};

/// The base offset the gait adds to the nominal planar pose, in the base's heading frame.
struct GaitOffset {
  double lateral = 0.0;   // m, +y (left)
  double vertical = 0.0;  // m, +z
  double roll = 0.0;      // rad, about the heading x axis
};

class GaitAnimator {
 public:
  static Result<GaitAnimator> Create(const GaitConfig& config);

  /// Advances the stride phase by dt seconds at body velocity v.
  void Advance(const Twist2D& velocity, double dt);

  double phase() const { return phase_; }
  /// Strides per second at this body velocity.
  double Cadence(const Twist2D& velocity) const;
  GaitOffset Offset() const;
  /// Joint name (as in models/digit.xml) and angle in rad, for rendering the gait.
  std::vector<std::pair<std::string, double>> JointAngles() const;

 private:
  explicit GaitAnimator(const GaitConfig& config) : config_(config) {}
  GaitConfig config_;
  double phase_ = 0.0;
  Twist2D velocity_;
};

}  // namespace bipednav::sim
