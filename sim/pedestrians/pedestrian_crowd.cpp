#include "sim/pedestrians/pedestrian_crowd.hpp"

#include <algorithm>
#include <cmath>

#include "sim/scenario/obstacle_geometry.hpp"

namespace bipednav::sim {
namespace {

// Standard normal from two 53-bit uniforms (Box–Muller): the same numbers on every platform.
double Gaussian(std::mt19937_64& rng) {
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); };
  const double u1 = uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

// Nearest point of a static obstacle's surface (or its inside) to p.
Eigen::Vector2d NearestSurfacePoint(const Obstacle& o, const ObstacleState& s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d c(s.x, s.y);
  if (o.shape == ObstacleShape::kCylinder) {
    const Eigen::Vector2d d = p - c;
    const double n = d.norm();
    return n > o.radius ? Eigen::Vector2d(c + o.radius * d / n) : p;
  }
  return NearestPointOfBox(o, s, p);
}

}  // namespace

PedestrianCrowd::PedestrianCrowd(const Scenario& scenario, std::uint64_t seed, double robot_radius,
                                 const SocialForceParams& params)
    : scenario_(scenario), params_(params), robot_radius_(robot_radius), states_(scenario.obstacles.size()) {
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const Obstacle& o = scenario.obstacles[i];
    states_[i] = StateAt(o, 0.0);
    if (o.changes_over_time()) changing_.push_back(i);  // the others keep their state at t = 0
    if (!o.social_force) continue;
    Agent a;
    a.index = i;
    a.position = o.xy;
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(i), 0x50c1a1u};
    a.rng.seed(seq);
    agents_.push_back(std::move(a));
  }
}

Eigen::Vector2d PedestrianCrowd::Acceleration(const Agent& a, const Eigen::Vector2d& robot,
                                              const Eigen::Vector2d& robot_velocity) const {
  const SocialForceMotion& m = *scenario_.obstacles[a.index].social_force;
  const Eigen::Vector2d to_goal = m.goal - a.position;
  const double dist = to_goal.norm();
  const Eigen::Vector2d e = dist > 1e-9 ? Eigen::Vector2d(to_goal / dist) : Eigen::Vector2d::Zero();
  Eigen::Vector2d f = DrivingForce(a.velocity, e, a.arrived ? 0.0 : m.desired_speed, m.relaxation_time);
  const double radius = scenario_.obstacles[a.index].radius;
  auto repel = [&](const Eigen::Vector2d& other, const Eigen::Vector2d& other_velocity, double other_radius) {
    const Eigen::Vector2d fab =
        PedestrianRepulsion(a.position - other, other_velocity * params_.step_time, radius + other_radius, params_);
    f += PerceptionWeight(e, fab, params_) * fab;
  };
  repel(robot, robot_velocity, robot_radius_);
  for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
    const ObstacleState& s = states_[i];
    if (i == a.index || !s.present) continue;
    const Obstacle& o = scenario_.obstacles[i];
    if (o.is_dynamic()) {
      repel(Eigen::Vector2d(s.x, s.y), Eigen::Vector2d(s.vx, s.vy), PlanarRadius(o));
    } else {
      f += BoundaryRepulsion(a.position - NearestSurfacePoint(o, s, a.position), radius, params_);
    }
  }
  if (scenario_.walls) {
    const Walls& w = *scenario_.walls;
    const Eigen::Vector2d& p = a.position;
    for (const Eigen::Vector2d& q : {Eigen::Vector2d(w.min.x(), p.y()), Eigen::Vector2d(w.max.x(), p.y()),
                                     Eigen::Vector2d(p.x(), w.min.y()), Eigen::Vector2d(p.x(), w.max.y())}) {
      f += BoundaryRepulsion(p - q, radius, params_);
    }
  }
  return f + a.noise;
}

void PedestrianCrowd::Advance(double t, const Eigen::Vector2d& robot, const Eigen::Vector2d& robot_velocity) {
  const double dt = started_ ? t - time_ : 0.0;
  started_ = true;
  time_ = t;
  for (const std::size_t i : changing_) {
    const Obstacle& o = scenario_.obstacles[i];
    if (o.social_force) {
      states_[i].present = o.appear <= t && t < o.vanish;
    } else {
      states_[i] = StateAt(o, t);
    }
  }
  if (dt <= 0.0) return;
  std::vector<Eigen::Vector2d> accel(agents_.size(), Eigen::Vector2d::Zero());
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    Agent& a = agents_[k];
    const Obstacle& o = scenario_.obstacles[a.index];
    if (t < o.social_force->start || !states_[a.index].present) continue;
    if (o.social_force->fluctuation > 0.0 && t >= a.next_noise_time) {
      a.noise = o.social_force->fluctuation * Eigen::Vector2d(Gaussian(a.rng), Gaussian(a.rng));
      a.next_noise_time = t + kFluctuationPeriod;
    }
    if (a.arrived) a.noise.setZero();
    accel[k] = Acceleration(a, robot, robot_velocity);
  }
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    Agent& a = agents_[k];
    const SocialForceMotion& m = *scenario_.obstacles[a.index].social_force;
    if (t >= m.start && states_[a.index].present) {
      const double v_max = m.max_speed > 0.0 ? m.max_speed : params_.max_speed_factor * m.desired_speed;
      a.velocity += accel[k] * dt;
      const double speed = a.velocity.norm();
      if (speed > v_max) a.velocity *= v_max / speed;
      a.position += a.velocity * dt;
      if (!a.arrived && (m.goal - a.position).norm() < kArrival) a.arrived = true;
    }
    ObstacleState& s = states_[a.index];
    s.x = a.position.x();
    s.y = a.position.y();
    s.vx = a.velocity.x();
    s.vy = a.velocity.y();
  }
}

}  // namespace bipednav::sim
