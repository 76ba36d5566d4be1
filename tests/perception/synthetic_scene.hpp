// Test/benchmark support: analytic ray casting of a depth camera over a flat floor (z = 0) with
// vertical cylinders and axis-aligned boxes, producing DepthClouds as the simulator will
// (sensor frame x forward, y left, z up; nav/common/sensor_data.hpp). Header-only, used by
// tests/perception, tests/mapping and bench/mapping. The truth label of each point is kept.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "nav/common/sensor_data.hpp"

namespace bipednav::synthetic {

struct Cylinder {
  double x = 0.0, y = 0.0, radius = 0.15, height = 1.2;
};
struct Box {  // axis-aligned, standing on the floor
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0, height = 1.0;
};
struct Scene {
  bool floor = true;  // the plane z = 0
  std::vector<Cylinder> cylinders;
  std::vector<Box> boxes;
};

/// Pinhole depth camera (D430-like): fov in radians, depth limits in metres.
struct CameraModel {
  int width = 212;
  int height = 120;
  double hfov = 87.0 * M_PI / 180.0;
  double vfov = 58.0 * M_PI / 180.0;
  double min_depth = 0.2;
  double max_depth = 10.0;
};

constexpr int kLabelFloor = 0;  // labels: 0 floor, 1 + k cylinder k, 1000 + k box k

/// Front pelvis camera: (0.062, 0.025, -0.025) in the base, pitched 45° down
/// (docs/architecture.md).
inline Eigen::Isometry3d FrontCameraToBase() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.062, 0.025, -0.025);
  t.linear() = Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return t;
}
/// Rear pelvis camera: (0, 0.025, -0.025), facing backwards, pitched 45° down.
inline Eigen::Isometry3d RearCameraToBase() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.0, 0.025, -0.025);
  t.linear() = (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitY())).toRotationMatrix();
  return t;
}
/// Base pose at (x, y, yaw) with the cameras 0.95 m above the floor.
inline Eigen::Isometry3d BaseInOdom(double x, double y, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, 0.975);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

/// Smallest ray parameter t > 0 of o + t d hitting the scene, or +inf; sets *label.
inline double CastRay(const Scene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, int* label) {
  double best = std::numeric_limits<double>::infinity();
  if (s.floor && d.z() < 0.0) {
    best = -o.z() / d.z();
    *label = kLabelFloor;
  }
  for (std::size_t k = 0; k < s.cylinders.size(); ++k) {
    const Cylinder& c = s.cylinders[k];
    const double px = o.x() - c.x, py = o.y() - c.y;
    const double a = d.x() * d.x() + d.y() * d.y();
    const double b = 2.0 * (px * d.x() + py * d.y());
    const double cc = px * px + py * py - c.radius * c.radius;
    const double disc = b * b - 4.0 * a * cc;
    if (a > 1e-12 && disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / (2.0 * a);
      const double z = o.z() + t * d.z();
      if (t > 0.0 && t < best && z >= 0.0 && z <= c.height) {
        best = t;
        *label = 1 + static_cast<int>(k);
      }
    }
    if (d.z() < 0.0) {  // top cap
      const double t = (c.height - o.z()) / d.z();
      const double qx = px + t * d.x(), qy = py + t * d.y();
      if (t > 0.0 && t < best && qx * qx + qy * qy <= c.radius * c.radius) {
        best = t;
        *label = 1 + static_cast<int>(k);
      }
    }
  }
  for (std::size_t k = 0; k < s.boxes.size(); ++k) {
    const Box& bx = s.boxes[k];
    const double lo[3] = {bx.min_x, bx.min_y, 0.0};
    const double hi[3] = {bx.max_x, bx.max_y, bx.height};
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    bool hit = true;
    for (int a = 0; a < 3 && hit; ++a) {
      if (std::fabs(d[a]) < 1e-12) {
        hit = o[a] >= lo[a] && o[a] <= hi[a];
      } else {
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        hit = t0 <= t1;
      }
    }
    if (hit && t0 > 0.0 && t0 < best) {
      best = t0;
      *label = 1000 + static_cast<int>(k);
    }
  }
  return best;
}

/// Renders one depth frame; points in the sensor frame, optional truth labels aligned with them.
inline DepthCloud RenderDepth(const Scene& scene, const CameraModel& cam, const Eigen::Isometry3d& sensor_to_base,
                              const Eigen::Isometry3d& base_in_odom, std::vector<int>* labels = nullptr) {
  DepthCloud cloud;
  cloud.sensor_to_base = sensor_to_base;
  cloud.width = cam.width;
  cloud.height = cam.height;
  const Eigen::Isometry3d sensor_in_odom = base_in_odom * sensor_to_base;
  const double fx = 0.5 * cam.width / std::tan(0.5 * cam.hfov);
  const double fy = 0.5 * cam.height / std::tan(0.5 * cam.vfov);
  cloud.points.reserve(static_cast<std::size_t>(cam.width) * static_cast<std::size_t>(cam.height));
  if (labels != nullptr) labels->clear();
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      // Sensor-frame direction with unit forward component: its t is the depth.
      const Eigen::Vector3d dir(1.0, -(u + 0.5 - 0.5 * cam.width) / fx, -(v + 0.5 - 0.5 * cam.height) / fy);
      int label = -1;
      const double t = CastRay(scene, sensor_in_odom.translation(), sensor_in_odom.linear() * dir, &label);
      if (!(t >= cam.min_depth && t <= cam.max_depth)) continue;
      cloud.points.push_back((t * dir).cast<float>());
      cloud.pixels.push_back(v * cam.width + u);
      if (labels != nullptr) labels->push_back(label);
    }
  }
  return cloud;
}

/// Stereo depth noise as the simulator's D430 model: each point moves along its ray by a
/// Gaussian depth error of stddev coeff · depth² (depth = sensor-frame x).
template <class Rng>
void AddStereoNoise(DepthCloud* cloud, double coeff, Rng& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  for (Eigen::Vector3f& p : cloud->points) {
    const double depth = p.x();
    const double noisy = depth + coeff * depth * depth * unit(rng);
    p *= static_cast<float>(noisy / depth);
  }
}

}  // namespace bipednav::synthetic
