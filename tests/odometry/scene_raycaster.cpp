#include "tests/odometry/scene_raycaster.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace bipednav::odometry::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void Consider(double s, HitKind kind, int index, const Eigen::Vector3d& n, double lo, Hit* best) {
  if (s > lo && s < best->range) *best = Hit{s, kind, index, n};
}

}  // namespace

Hit Scene::Raycast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t, double min_range,
                   double max_range) const {
  Hit best{max_range, HitKind::kNone, -1, Eigen::Vector3d::Zero()};
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const double den = planes[i].normal.dot(d);
    if (std::abs(den) < 1e-12) continue;
    const double s = -(planes[i].normal.dot(o) + planes[i].offset) / den;
    Consider(s, HitKind::kPlane, static_cast<int>(i), planes[i].normal, min_range, &best);
  }
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    const SceneCylinder& c = cylinders[i];
    const Eigen::Vector2d cc = c.centre + c.velocity * t;
    const Eigen::Vector2d oc = o.head<2>() - cc;
    const double a = d.head<2>().squaredNorm();
    const double b = oc.dot(d.head<2>());
    const double cq = oc.squaredNorm() - c.radius * c.radius;
    if (a > 1e-12) {
      const double disc = b * b - a * cq;
      if (disc >= 0.0) {
        for (const double s : {(-b - std::sqrt(disc)) / a, (-b + std::sqrt(disc)) / a}) {
          const double z = o.z() + s * d.z();
          if (z < c.z_min || z > c.z_max) continue;
          Eigen::Vector3d n;
          n << (oc + s * d.head<2>()) / c.radius, 0.0;
          Consider(s, HitKind::kCylinder, static_cast<int>(i), n, min_range, &best);
        }
      }
    }
    for (const double zc : {c.z_min, c.z_max}) {  // caps
      if (std::abs(d.z()) < 1e-12) continue;
      const double s = (zc - o.z()) / d.z();
      if ((oc + s * d.head<2>()).squaredNorm() <= c.radius * c.radius)
        Consider(s, HitKind::kCylinder, static_cast<int>(i), Eigen::Vector3d::UnitZ(), min_range, &best);
    }
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const SceneBox& b = boxes[i];
    const Eigen::Vector2d bc = b.centre + b.velocity * t;
    const Eigen::Rotation2Dd rot(-b.yaw);
    Eigen::Vector3d lo, ld;
    lo << rot * (o.head<2>() - bc), o.z();
    ld << rot * d.head<2>(), d.z();
    const Eigen::Vector3d hi(0.5 * b.size.x(), 0.5 * b.size.y(), b.z_max);
    const Eigen::Vector3d lo_b(-0.5 * b.size.x(), -0.5 * b.size.y(), b.z_min);
    double t0 = -kInf, t1 = kInf;
    int axis = -1;
    bool miss = false;
    for (int k = 0; k < 3 && !miss; ++k) {
      if (std::abs(ld(k)) < 1e-12) {
        miss = lo(k) < lo_b(k) || lo(k) > hi(k);
        continue;
      }
      double a0 = (lo_b(k) - lo(k)) / ld(k), a1 = (hi(k) - lo(k)) / ld(k);
      if (a0 > a1) std::swap(a0, a1);
      if (a0 > t0) {
        t0 = a0;
        axis = k;
      }
      t1 = std::min(t1, a1);
      miss = t0 > t1;
    }
    if (miss || axis < 0) continue;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n(axis) = ld(axis) > 0 ? -1.0 : 1.0;
    n.head<2>() = Eigen::Rotation2Dd(b.yaw) * n.head<2>();
    Consider(t0, HitKind::kBox, static_cast<int>(i), n, min_range, &best);
  }
  if (best.kind == HitKind::kNone) best.range = kInf;
  return best;
}

Scene Scene::Room(const Eigen::Vector2d& mn, const Eigen::Vector2d& mx, double h) {
  Scene s;
  s.planes.push_back(ScenePlane{Eigen::Vector3d::UnitZ(), 0.0});
  const double w = 0.1;
  const Eigen::Vector2d c = 0.5 * (mn + mx), e = mx - mn;
  s.boxes.push_back(SceneBox{{c.x(), mn.y() - w / 2}, {e.x() + 2 * w, w}, 0.0, 0.0, h, {0, 0}});
  s.boxes.push_back(SceneBox{{c.x(), mx.y() + w / 2}, {e.x() + 2 * w, w}, 0.0, 0.0, h, {0, 0}});
  s.boxes.push_back(SceneBox{{mn.x() - w / 2, c.y()}, {w, e.y()}, 0.0, 0.0, h, {0, 0}});
  s.boxes.push_back(SceneBox{{mx.x() + w / 2, c.y()}, {w, e.y()}, 0.0, 0.0, h, {0, 0}});
  return s;
}

Scene Scene::FurnishedRoom() {
  Scene s = Room({-2.0, -4.0}, {8.0, 4.0}, 2.2);
  s.boxes.push_back(SceneBox{{3.0, 1.5}, {0.5, 1.0}, 0.0, 0.0, 1.0, {0, 0}});
  s.boxes.push_back(SceneBox{{5.5, -1.5}, {1.0, 0.5}, 0.4, 0.0, 1.0, {0, 0}});
  for (const auto& xy : {Eigen::Vector2d(1.5, -1.5), Eigen::Vector2d(4.0, 0.2), Eigen::Vector2d(6.5, 2.5),
                         Eigen::Vector2d(0.5, 2.5), Eigen::Vector2d(-1.0, -2.5)})
    s.cylinders.push_back(SceneCylinder{xy, 0.15, 0.0, 1.2, {0, 0}});
  return s;
}

Scene Scene::Hall() {
  Scene s = Room({-8.0, -8.0}, {12.0, 8.0}, 3.0);
  s.boxes.push_back(SceneBox{{3.0, 1.5}, {0.5, 1.0}, 0.0, 0.0, 1.0, {0, 0}});
  s.boxes.push_back(SceneBox{{-2.5, -2.0}, {1.0, 0.5}, 0.4, 0.0, 1.0, {0, 0}});
  s.boxes.push_back(SceneBox{{1.0, -4.0}, {1.0, 1.0}, 0.0, 0.0, 2.0, {0, 0}});
  for (const auto& xy : {Eigen::Vector2d(1.5, -1.5), Eigen::Vector2d(4.0, 0.2), Eigen::Vector2d(-3.0, 2.5),
                         Eigen::Vector2d(0.5, 2.5), Eigen::Vector2d(5.0, -3.0)})
    s.cylinders.push_back(SceneCylinder{xy, 0.15, 0.0, 1.2, {0, 0}});
  return s;
}

Scene Scene::PaperSim1() {
  Scene s = Room({-0.5, -0.5}, {6.5, 6.5}, 1.5);
  for (const double x : {1.5, 3.0, 4.5})
    for (const double y : {1.5, 3.0, 4.5}) s.cylinders.push_back(SceneCylinder{{x, y}, 0.15, 0.0, 1.2, {0, 0}});
  return s;
}

LidarSweep CastSweep(const Scene& scene, const Trajectory& trajectory, double stamp, const SweepOptions& o,
                     std::vector<Hit>* hits) {
  LidarSweep sweep;
  sweep.stamp = stamp;
  sweep.period = o.period;
  sweep.num_rings = o.rings;
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> noise(0.0, o.range_noise_sigma > 0.0 ? o.range_noise_sigma : 1.0);
  if (hits) hits->clear();
  std::vector<Eigen::Vector3d> beams(static_cast<std::size_t>(o.rings));
  for (int r = 0; r < o.rings; ++r) {
    const double e = (o.min_elevation_deg + (o.max_elevation_deg - o.min_elevation_deg) * r /
                                                std::max(o.rings - 1, 1)) * M_PI / 180.0;
    beams[r] = Eigen::Vector3d(std::cos(e), 0.0, std::sin(e));
  }
  for (int c = 0; c < o.columns; ++c) {
    const double tc = o.period * c / o.columns;
    const double az = M_PI - 2.0 * M_PI * c / o.columns;  // clockwise from behind
    const Eigen::Matrix3d Raz = Eigen::AngleAxisd(az, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int r = 0; r < o.rings; ++r) {
      const double t = tc + 2.304e-6 * r;
      const Eigen::Isometry3d T = trajectory(stamp + t);
      const Eigen::Vector3d dir_s = Raz * beams[r];
      const Hit h = scene.Raycast(T.translation(), T.linear() * dir_s, stamp + t, o.min_range, o.max_range);
      if (h.kind == HitKind::kNone) continue;
      const double range = h.range + (o.range_noise_sigma > 0.0 ? noise(rng) : 0.0);
      LidarPoint p;
      p.position = (range * dir_s).cast<float>();
      p.ring = static_cast<std::uint16_t>(r);
      p.time_in_sweep = static_cast<float>(t);
      sweep.points.push_back(p);
      if (hits) hits->push_back(h);
    }
  }
  return sweep;
}

Trajectory WalkingBaseTrajectory(const WalkOptions& w) {
  constexpr double kDt = 1e-3;
  const int n = static_cast<int>(w.duration / kDt) + 2;
  auto table = std::make_shared<std::vector<Eigen::Vector3d>>(static_cast<std::size_t>(n));
  Eigen::Vector3d s = w.start;
  for (int i = 0; i < n; ++i) {
    (*table)[i] = s;
    const double t = (i + 0.5) * kDt;
    double rate = 0.0;
    for (const auto& seg : w.yaw_rate) {
      if (t < seg.first) {
        rate = seg.second;
        break;
      }
    }
    const double mid_yaw = s.z() + 0.5 * rate * kDt;
    s += Eigen::Vector3d(w.speed * std::cos(mid_yaw) * kDt, w.speed * std::sin(mid_yaw) * kDt, rate * kDt);
  }
  return [table, w](double t) {
    const double u = std::clamp(t / kDt, 0.0, static_cast<double>(table->size() - 2));
    const auto i = static_cast<std::size_t>(u);
    const Eigen::Vector3d q = (*table)[i] + (u - i) * ((*table)[i + 1] - (*table)[i]);
    const double ph = 2.0 * M_PI * t;
    const Eigen::Vector2d left(-std::sin(q.z()), std::cos(q.z()));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() << q.head<2>() + w.sway * std::sin(ph) * left, 1.0 + w.bob * std::sin(2.0 * ph);
    T.linear() = (Eigen::AngleAxisd(q.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(0.5 * w.roll_pitch * std::sin(2.0 * ph), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(w.roll_pitch * std::sin(ph), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return T;
  };
}

Eigen::Isometry3d DigitSensorToBase() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 0.025, 0.0, 0.475;
  return T;
}

Trajectory SensorTrajectory(const Trajectory& base, const Eigen::Isometry3d& sensor_to_base) {
  return [base, sensor_to_base](double t) { return base(t) * sensor_to_base; };
}

}  // namespace bipednav::odometry::testing
