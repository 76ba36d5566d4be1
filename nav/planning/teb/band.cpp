#include "nav/planning/teb/band.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::planning {

double Band::TotalTime() const { return TimeAt(NumPoses() - 1); }

double Band::TimeAt(int k) const {
  double t = 0.0;
  for (int i = 0; i < k; ++i) t += Dt(i);
  return t;
}

std::vector<TimedPose> Band::TimedPoses() const {
  std::vector<TimedPose> out;
  double t = 0.0;
  for (int k = 0; k < NumPoses(); ++k) {
    out.push_back({PoseAt(k), t});
    if (k + 1 < NumPoses()) t += Dt(k);
  }
  return out;
}

Band Band::FromPoses(const std::vector<Pose2D>& poses, const std::vector<double>& dts) {
  Band band;
  const int n = static_cast<int>(poses.size());
  band.b.resize(4 * n - 1);
  for (int k = 0; k < n; ++k) {
    band.b[4 * k] = poses[k].x;
    band.b[4 * k + 1] = poses[k].y;
    band.b[4 * k + 2] = poses[k].yaw;
    if (k + 1 < n) band.b[4 * k + 3] = dts[k];
  }
  return band;
}

namespace {

double EstimateDt(const Pose2D& a, const Pose2D& b, const TebConfig& c) {
  const double dist = Distance(a, b);
  const double dth = std::abs(AngleDiff(b.yaw, a.yaw));
  return std::max({dist / c.max_vel_x, dth / c.max_vel_theta, c.dt_min});
}

std::vector<double> EstimateDts(const std::vector<Pose2D>& poses, const TebConfig& c) {
  std::vector<double> dts;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) dts.push_back(EstimateDt(poses[k], poses[k + 1], c));
  return dts;
}

// Keeps yaw continuous (unwrapped) along the band so that β differences stay small.
void Unwrap(std::vector<Pose2D>& poses) {
  for (std::size_t k = 1; k < poses.size(); ++k) {
    poses[k].yaw = poses[k - 1].yaw + AngleDiff(poses[k].yaw, poses[k - 1].yaw);
  }
}

}  // namespace

Band InitBandAlongPath(const std::vector<Eigen::Vector2d>& polyline, double start_yaw,
                       double goal_yaw, const TebConfig& c) {
  const double step = c.max_vel_x * c.dt_ref;
  std::vector<Pose2D> poses;
  poses.push_back({polyline.front().x(), polyline.front().y(), start_yaw});
  double heading = start_yaw;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i];
    const Eigen::Vector2d d = polyline[i + 1] - a;
    const double len = d.norm();
    if (len < 1e-9) continue;
    heading = std::atan2(d.y(), d.x());
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int p = 1; p <= pieces; ++p) {
      const Eigen::Vector2d q = a + d * (static_cast<double>(p) / pieces);
      poses.push_back({q.x(), q.y(), heading});
    }
  }
  if (poses.size() < 2) poses.push_back(poses.front());
  poses.back().yaw = goal_yaw;
  // Pad to min_samples by splitting the longest segments (pure rotations included).
  while (static_cast<int>(poses.size()) < c.min_samples) {
    std::size_t best = 0;
    double best_len = -1.0;
    for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
      const double len = Distance(poses[k], poses[k + 1]) +
                         std::abs(AngleDiff(poses[k + 1].yaw, poses[k].yaw)) * 0.1;
      if (len > best_len) { best_len = len; best = k; }
    }
    const Pose2D& a = poses[best];
    const Pose2D& b = poses[best + 1];
    const Pose2D mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), a.yaw + 0.5 * AngleDiff(b.yaw, a.yaw)};
    poses.insert(poses.begin() + static_cast<long>(best) + 1, mid);
  }
  Unwrap(poses);
  return Band::FromPoses(poses, EstimateDts(poses, c));
}

bool AutoResize(Band& band, const TebConfig& c) {
  std::vector<Pose2D> poses;
  std::vector<double> dts;
  for (int k = 0; k < band.NumPoses(); ++k) poses.push_back(band.PoseAt(k));
  for (int k = 0; k < band.NumSegments(); ++k) dts.push_back(band.Dt(k));
  bool changed = false;
  for (std::size_t k = 0; k < dts.size(); ++k) {
    if (dts[k] > c.dt_ref + c.dt_hysteresis && static_cast<int>(poses.size()) < c.max_samples) {
      const Pose2D& a = poses[k];
      const Pose2D& b = poses[k + 1];
      const Pose2D mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), a.yaw + 0.5 * AngleDiff(b.yaw, a.yaw)};
      poses.insert(poses.begin() + static_cast<long>(k) + 1, mid);
      const double half = 0.5 * dts[k];
      dts[k] = half;
      dts.insert(dts.begin() + static_cast<long>(k) + 1, half);
      ++k;  // skip the new half; it is re-checked next call
      changed = true;
    } else if (dts[k] < c.dt_ref - c.dt_hysteresis &&
               static_cast<int>(poses.size()) > c.min_samples) {
      if (k + 1 < dts.size()) {  // remove pose k+1, merge its intervals
        dts[k] += dts[k + 1];
        dts.erase(dts.begin() + static_cast<long>(k) + 1);
        poses.erase(poses.begin() + static_cast<long>(k) + 1);
        changed = true;
      } else if (k > 0) {  // last segment: remove pose k (never the fixed goal)
        dts[k - 1] += dts[k];
        dts.erase(dts.begin() + static_cast<long>(k));
        poses.erase(poses.begin() + static_cast<long>(k));
        changed = true;
      }
    }
  }
  if (changed) band = Band::FromPoses(poses, dts);
  return changed;
}

bool UpdateBandEnds(Band& band, const Pose2D& start, const Pose2D& goal, const TebConfig& c) {
  const int n = band.NumPoses();
  const Pose2D old_goal = band.PoseAt(n - 1);
  if (Distance(old_goal, goal) > c.force_reinit_new_goal_dist) return false;
  // Drop poses the robot has passed: the nearest of the first poses becomes the new start.
  int nearest = 0;
  double best = Distance(band.PoseAt(0), start);
  const int lookahead = std::min(n - 1, 10);
  for (int k = 1; k < lookahead; ++k) {
    const double d = Distance(band.PoseAt(k), start);
    if (d < best) { best = d; nearest = k; }
  }
  std::vector<Pose2D> poses;
  std::vector<double> dts;
  for (int k = nearest; k < n; ++k) poses.push_back(band.PoseAt(k));
  for (int k = nearest; k < n - 1; ++k) dts.push_back(band.Dt(k));
  poses.front() = start;
  poses.back() = goal;
  if (poses.size() < 2) {
    poses.push_back(goal);
    dts.push_back(c.dt_ref);
  }
  Unwrap(poses);
  for (std::size_t k = 0; k < dts.size(); ++k) {
    dts[k] = std::max(dts[k], EstimateDt(poses[k], poses[k + 1], c) * 0.5);
  }
  band = Band::FromPoses(poses, dts);
  while (band.NumPoses() < c.min_samples && AutoResize(band, c)) {
  }
  return true;
}

}  // namespace bipednav::planning
