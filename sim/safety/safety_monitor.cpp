#include "sim/safety/safety_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/safety/planar_distance.hpp"
#include "sim/safety/social_metrics.hpp"
#include "sim/scenario/obstacle_motion.hpp"
#include "sim/world/collision_bits.hpp"
#include "sim/world/point_grid.hpp"
#include "sim/world/world_xml.hpp"

namespace bipednav::sim {
namespace {

struct GeomFootprint {
  Stadium stadium;          // capsules, spheres, bounding circles
  std::optional<OrientedRect> rect;  // boxes: their planar footprint (boxes stay near upright)
  double z_min, z_max;
};

GeomFootprint Footprint(const mjModel* m, const mjData* d, int g) {
  const double* p = d->geom_xpos + 3 * g;
  const double* R = d->geom_xmat + 9 * g;
  const double* size = m->geom_size + 3 * g;
  const Eigen::Vector3d c(p[0], p[1], p[2]);
  const Eigen::Vector3d axis(R[2], R[5], R[8]);  // local z axis in world
  GeomFootprint f;
  switch (m->geom_type[g]) {
    case mjGEOM_CAPSULE: {
      const Eigen::Vector3d a = c - size[1] * axis, b = c + size[1] * axis;
      f.stadium = Stadium{a.head<2>(), b.head<2>(), size[0]};
      f.z_min = std::min(a.z(), b.z()) - size[0];
      f.z_max = std::max(a.z(), b.z()) + size[0];
      return f;
    }
    case mjGEOM_SPHERE:
      f.stadium = Stadium{c.head<2>(), c.head<2>(), size[0]};
      f.z_min = c.z() - size[0];
      f.z_max = c.z() + size[0];
      return f;
    case mjGEOM_BOX: {
      const double yaw = std::atan2(R[3], R[0]);
      f.rect = OrientedRect{c.head<2>(), Eigen::Vector2d(size[0], size[1]), yaw};
      f.stadium = Stadium{c.head<2>(), c.head<2>(), m->geom_rbound[g]};
      f.z_min = c.z() - size[2];
      f.z_max = c.z() + size[2];
      return f;
    }
    default: {  // cylinder and others: conservative bounding sphere
      const double r = m->geom_rbound[g];
      f.stadium = Stadium{c.head<2>(), c.head<2>(), r};
      f.z_min = c.z() - r;
      f.z_max = c.z() + r;
      return f;
    }
  }
}

}  // namespace

SafetyMonitor::SafetyMonitor(const World& world) {
  const mjModel* m = world.model();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_group[g] == kRobotCollisionGroup && m->geom_contype[g] != 0) robot_geoms_.push_back(g);
  }
  const Scenario& s = world.scenario();
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    const bool fixed = !o.is_dynamic() && o.appear <= 0.0 && !std::isfinite(o.vanish);
    const double bound = o.shape == ObstacleShape::kCylinder ? o.radius : 0.5 * o.size.norm();
    (fixed ? fixed_ : scheduled_).push_back(Candidate{i, bound, o.height, StateAt(o, 0.0), 0.0});
  }
  std::vector<Eigen::Vector2d> centres;
  for (const Candidate& c : fixed_) {
    centres.emplace_back(c.state.x, c.state.y);
    max_fixed_bound_ = std::max(max_fixed_bound_, c.bound);
  }
  fixed_grid_ = PointGrid(centres, kFixedGridCell);
}

// Exact minimum over (robot geom, obstacle) pairs, evaluated only for obstacles that can hold it:
// with c and R the circle around the robot's footprints, an obstacle (centre c_o, bounding radius
// r_o) is at least |c_o - c| - R - r_o away and, when some robot geom spans its height, at most
// |c_o - c| + R (a geom's centre lies within R of c). Obstacles whose lower bound exceeds the
// smallest upper bound are skipped: the result is the same as over all pairs. The fixed
// obstacles are found through a grid of their centres (point_grid.hpp: the exact nearest centre,
// then the cells within reach), the scheduled ones by a pass over them, so the cost does not grow
// with far fixed obstacles.
double SafetyMonitor::Clearance(const World& world) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const Scenario& s = world.scenario();
  double best = std::numeric_limits<double>::infinity();
  if (robot_geoms_.empty()) return best;
  std::vector<GeomFootprint> feet;
  feet.reserve(robot_geoms_.size());
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  double z_min = INFINITY;
  for (int g : robot_geoms_) {
    feet.push_back(Footprint(m, d, g));
    const Stadium& st = feet.back().stadium;
    for (const Eigen::Vector2d& p : {st.a, st.b}) {
      lo = lo.cwiseMin(p - Eigen::Vector2d::Constant(st.radius));
      hi = hi.cwiseMax(p + Eigen::Vector2d::Constant(st.radius));
    }
    z_min = std::min(z_min, feet.back().z_min);
  }
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const double reach = 0.5 * (hi - lo).norm();
  // Pass 1: squared centre distances, and the smallest.
  double nearest_sq = INFINITY;
  auto gap_sq = [&](Candidate& c) {
    c.gap_sq = z_min > c.height ? INFINITY : (Eigen::Vector2d(c.state.x, c.state.y) - centre).squaredNorm();
    nearest_sq = std::min(nearest_sq, c.gap_sq);
  };
  // The fixed obstacles through their grid: the nearest centre, exactly as a pass over all.
  nearest_sq = fixed_grid_.NearestSquaredDistance(centre, [&](int i) { return z_min <= fixed_[i].height; });
  for (Candidate& c : scheduled_) {
    c.state = world.obstacle_states()[c.index];
    if (c.state.present) {
      gap_sq(c);
    } else {
      c.gap_sq = INFINITY;
    }
  }
  // Pass 2: exact distances where the lower bound gap - reach - r_o can reach the upper bound.
  const double upper = std::sqrt(nearest_sq) + reach;
  candidates_.clear();
  auto consider = [&](const Candidate& c) {
    const double within = upper + reach + c.bound;
    if (c.gap_sq <= within * within) candidates_.push_back(c);
  };
  if (std::isfinite(nearest_sq)) {
    const Eigen::Vector2d half = Eigen::Vector2d::Constant(upper + reach + max_fixed_bound_);
    fixed_grid_.ForEachInBox(centre - half, centre + half, [&](int i) {
      gap_sq(fixed_[i]);
      consider(fixed_[i]);
    });
  }
  for (const Candidate& c : scheduled_) consider(c);
  for (const Candidate& cand : candidates_) {
    const Obstacle& o = s.obstacles[cand.index];
    const Eigen::Vector2d center(cand.state.x, cand.state.y);
    const OrientedRect obstacle_rect{center, 0.5 * o.size, cand.state.yaw};
    for (const GeomFootprint& f : feet) {
      if (f.z_min > o.height) continue;
      double dist = 0.0;
      if (f.rect) {
        dist = o.shape == ObstacleShape::kCylinder ? StadiumRectDistance(Stadium{center, center, o.radius}, *f.rect)
                                                   : RectRectDistance(*f.rect, obstacle_rect);
      } else {
        dist = o.shape == ObstacleShape::kCylinder ? StadiumCircleDistance(f.stadium, center, o.radius)
                                                   : StadiumRectDistance(f.stadium, obstacle_rect);
      }
      best = std::min(best, dist);
    }
  }
  if (!s.walls) return best;
  for (const GeomFootprint& f : feet) {
    if (f.z_min > kWallHeight) continue;
    // Inside the room the nearest wall is the nearest room edge.
    const Walls& w = *s.walls;
    std::vector<Eigen::Vector2d> points = {f.stadium.a, f.stadium.b};
    double radius = f.stadium.radius;
    if (f.rect) {
      points = Corners(*f.rect);
      radius = 0.0;
    }
    for (const Eigen::Vector2d& p : points) {
      const double edge = std::min({p.x() - w.min.x(), w.max.x() - p.x(), p.y() - w.min.y(), w.max.y() - p.y()});
      best = std::min(best, std::max(0.0, edge - radius));
    }
  }
  return best;
}

void SafetyMonitor::Sample(const World& world, double t, const Pose2D& planar, const Eigen::Vector2d& velocity) {
  const bool touching = world.RobotContacts() > 0;
  if (touching) {
    if (t - last_contact_time_ > kEpisodeGap) {
      ++collisions_;
      const Fault f = ContactFault(world.scenario(), world.obstacle_states(), Eigen::Vector2d(planar.x, planar.y), velocity);
      ++(f == Fault::kRobot ? robot_at_fault_ : obstacle_at_fault_);
    }
    last_contact_time_ = t;
  }
  in_collision_ = touching;
  current_clearance_ = touching ? 0.0 : Clearance(world);
  min_clearance_ = std::min(min_clearance_, current_clearance_);
  if (has_last_) path_length_ += Distance(last_, planar);
  last_ = planar;
  has_last_ = true;
}

}  // namespace bipednav::sim
