#include "nav/perception/moving_obstacle_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

#include "nav/perception/circle_fit.hpp"

namespace bipednav::perception {

namespace {

/// The cell (i, j) as one hash key: i in the high 32 bits, j in the low ones. Shifted as unsigned
/// (a left shift of a negative signed value is undefined behaviour, which UBSan reported).
std::int64_t Key(std::int32_t i, std::int32_t j) {
  const std::uint64_t bits = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
                             static_cast<std::uint64_t>(static_cast<std::uint32_t>(j));
  return static_cast<std::int64_t>(bits);
}

}  // namespace

Result<void> Validate(const MovingObstacleTrackerConfig& c) {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(c.cell_size)) return MakeError("MovingObstacleTrackerConfig: cell_size must be > 0");
  if (!positive(c.max_cluster_radius)) return MakeError("MovingObstacleTrackerConfig: max_cluster_radius must be > 0");
  if (!positive(c.gate)) return MakeError("MovingObstacleTrackerConfig: gate must be > 0");
  if (!positive(c.max_speed)) return MakeError("MovingObstacleTrackerConfig: max_speed must be > 0");
  if (!positive(c.max_coast)) return MakeError("MovingObstacleTrackerConfig: max_coast must be > 0");
  if (!positive(c.history)) return MakeError("MovingObstacleTrackerConfig: history must be > 0");
  if (!positive(c.min_history) || c.min_history > c.history) {
    return MakeError("MovingObstacleTrackerConfig: min_history must be in (0, history]");
  }
  if (c.min_hits < 2) return MakeError("MovingObstacleTrackerConfig: min_hits must be >= 2");
  if (!(c.min_speed >= 0.0) || !(c.min_speed < c.max_speed)) {
    return MakeError("MovingObstacleTrackerConfig: need 0 <= min_speed < max_speed");
  }
  if (c.min_cluster_points < 1) return MakeError("MovingObstacleTrackerConfig: min_cluster_points must be >= 1");
  if (!std::isfinite(c.max_range)) return MakeError("MovingObstacleTrackerConfig: max_range must be finite");
  if (!positive(c.max_fit_residual)) return MakeError("MovingObstacleTrackerConfig: max_fit_residual must be > 0");
  if (!positive(c.max_circle_rms)) return MakeError("MovingObstacleTrackerConfig: max_circle_rms must be > 0");
  if (!(c.min_thickness >= 0.0)) return MakeError("MovingObstacleTrackerConfig: min_thickness must be >= 0");
  if (!(c.min_travel >= 0.0)) return MakeError("MovingObstacleTrackerConfig: min_travel must be >= 0");
  return {};
}

Result<MovingObstacleTracker> MovingObstacleTracker::Create(const MovingObstacleTrackerConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return MovingObstacleTracker(c);
}

std::vector<MovingObstacleTracker::Cluster> MovingObstacleTracker::ClusterPoints(const PointList& points,
                                                                              const Eigen::Vector2d* sensor_origin) const {
  struct Bin {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sum_sq = Eigen::Matrix2d::Zero();
    int count = 0;
    int label = -1;
    std::int32_t i = 0, j = 0;
  };
  const double inv = 1.0 / config_.cell_size;
  std::unordered_map<std::int64_t, Bin> bins;
  bins.reserve(points.size());
  // Each point's bin (none for a non-finite point), for the circle fit's pass over the points
  // (references into an unordered_map survive its rehashing).
  std::vector<const Bin*> point_bin(points.size(), nullptr);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3f& p = points[k];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    const auto i = static_cast<std::int32_t>(std::floor(p.x() * inv));
    const auto j = static_cast<std::int32_t>(std::floor(p.y() * inv));
    Bin& b = bins[Key(i, j)];
    point_bin[k] = &b;
    const Eigen::Vector2d q(p.x(), p.y());
    b.sum += q;
    b.sum_sq += q * q.transpose();
    ++b.count;
    b.i = i;
    b.j = j;
  }
  // Visit cells in (i, j) order so labels, and the output order, do not depend on hashing.
  std::vector<Bin*> order;
  order.reserve(bins.size());
  for (auto& kv : bins) order.push_back(&kv.second);
  std::sort(order.begin(), order.end(), [](const Bin* a, const Bin* b) { return a->i != b->i ? a->i < b->i : a->j < b->j; });
  std::vector<Cluster> clusters;
  std::vector<Bin*> stack, members;
  for (Bin* seed : order) {
    if (seed->label >= 0) continue;
    const int label = static_cast<int>(clusters.size());
    seed->label = label;
    stack.assign(1, seed);
    members.clear();
    while (!stack.empty()) {
      Bin* b = stack.back();
      stack.pop_back();
      members.push_back(b);
      for (int di = -1; di <= 1; ++di) {
        for (int dj = -1; dj <= 1; ++dj) {
          auto it = bins.find(Key(b->i + di, b->j + dj));
          if (it == bins.end() || it->second.label >= 0) continue;
          it->second.label = label;
          stack.push_back(&it->second);
        }
      }
    }
    Cluster c;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sum_sq = Eigen::Matrix2d::Zero();
    for (const Bin* b : members) {
      sum += b->sum;
      sum_sq += b->sum_sq;
      c.points += b->count;
    }
    c.position = sum / static_cast<double>(c.points);
    const Eigen::Matrix2d cov = sum_sq / static_cast<double>(c.points) - c.position * c.position.transpose();
    // Smaller eigenvalue of the symmetric 2x2 covariance, in closed form.
    const double half_trace = 0.5 * (cov(0, 0) + cov(1, 1));
    const double det = cov(0, 0) * cov(1, 1) - cov(0, 1) * cov(1, 0);
    const double minor = half_trace - std::sqrt(std::max(0.0, half_trace * half_trace - det));
    c.thickness = std::sqrt(std::max(0.0, minor));
    c.spread = std::sqrt(std::max(0.0, 2.0 * half_trace - minor));
    for (const Bin* b : members) {
      const Eigen::Vector2d centre((b->i + 0.5) * config_.cell_size, (b->j + 0.5) * config_.cell_size);
      c.radius = std::max(c.radius, (centre - c.position).norm());
    }
    c.radius += 0.5 * config_.cell_size;
    c.mean = c.position;
    c.extent_radius = c.radius;
    c.body_radius = c.radius;
    clusters.push_back(c);
  }
  if (!config_.fit_circles) return clusters;
  // Second pass: each cluster's circle (circle_fit.hpp) from its points, relative to its mean.
  std::vector<CircleMoments> moments;
  moments.reserve(clusters.size());
  for (const Cluster& c : clusters) moments.emplace_back(c.mean);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (point_bin[k] == nullptr) continue;
    moments[static_cast<std::size_t>(point_bin[k]->label)].Add(Eigen::Vector2d(points[k].x(), points[k].y()));
  }
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    Cluster& c = clusters[k];
    const std::optional<Circle> circle = FitCircle(moments[k]);
    // An arc's mean lies inside its circle; no circle is narrower than the points' spread
    // (points on a circle of radius R have variance at most R² / 2 along any axis, R² / 2
    // exactly for a half or a full circle: the floor sqrt(2 λ_major)), which also bounds the
    // fit's shrinking of a noisy, smeared arc. A visible arc bulges towards the sensor: a
    // circle centred nearer to it than the mean was fitted to a concave piece (the inside of a
    // corner or of a curved wall).
    if (!circle || !(circle->rms <= config_.max_circle_rms) || circle->radius > config_.max_cluster_radius ||
        (circle->centre - c.mean).norm() > circle->radius) {
      continue;
    }
    if (sensor_origin != nullptr && (circle->centre - *sensor_origin).norm() < (c.mean - *sensor_origin).norm()) continue;
    c.position = circle->centre;
    c.body_radius = std::max(circle->radius, std::sqrt(2.0) * c.spread);
    c.radius = c.body_radius + 0.5 * config_.cell_size;
    c.fitted = true;
  }
  // The disc about a fitted centre covers the cluster's cells too (the largest distance to a
  // member cell's centre plus half a cell), as the extent covers them about the mean.
  for (const auto& kv : bins) {
    const Bin& b = kv.second;
    Cluster& c = clusters[static_cast<std::size_t>(b.label)];
    if (!c.fitted) continue;
    const Eigen::Vector2d centre((b.i + 0.5) * config_.cell_size, (b.j + 0.5) * config_.cell_size);
    c.radius = std::max(c.radius, (centre - c.position).norm() + 0.5 * config_.cell_size);
  }
  return clusters;
}

void MovingObstacleTracker::Fit(Track* t) const {
  const auto& s = t->samples;
  const double t0 = s.back().first;
  if (s.size() < 2) {
    t->state.position = s.back().second;
    t->state.velocity.setZero();
    return;
  }
  double st = 0.0, stt = 0.0;
  Eigen::Vector2d sp = Eigen::Vector2d::Zero(), stp = Eigen::Vector2d::Zero();
  for (const auto& [stamp, p] : s) {
    const double dt = stamp - t0;
    st += dt;
    stt += dt * dt;
    sp += p;
    stp += dt * p;
  }
  const double n = static_cast<double>(s.size());
  const double det = n * stt - st * st;
  if (!(det > 1e-12)) {
    t->state.position = s.back().second;
    t->state.velocity.setZero();
    return;
  }
  t->state.velocity = (n * stp - st * sp) / det;
  t->state.position = (sp - t->state.velocity * st) / n;  // the line's value at t0 (dt = 0)
  double sum_sq = 0.0;
  for (const auto& [stamp, p] : s) sum_sq += (p - (t->state.position + t->state.velocity * (stamp - t0))).squaredNorm();
  t->fit_rms = std::sqrt(sum_sq / n);
}

void MovingObstacleTracker::Update(const PointList& obstacle_points, double stamp) {
  UpdateImpl(obstacle_points, stamp, nullptr);
}

void MovingObstacleTracker::Update(const PointList& obstacle_points, double stamp, const Eigen::Vector2d& sensor_origin) {
  UpdateImpl(obstacle_points, stamp, &sensor_origin);
}

void MovingObstacleTracker::UpdateImpl(const PointList& obstacle_points, double stamp,
                                       const Eigen::Vector2d* sensor_origin) {
  if (!std::isfinite(stamp) || stamp <= last_stamp_) return;
  last_stamp_ = stamp;
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return stamp - t.state.stamp > config_.max_coast; }),
                tracks_.end());
  std::vector<Cluster> clusters = ClusterPoints(obstacle_points, sensor_origin);
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                [&](const Cluster& c) {
                                  if (c.extent_radius > config_.max_cluster_radius || c.points < config_.min_cluster_points) return true;
                                  if (c.thickness < config_.min_thickness) return true;
                                  return sensor_origin != nullptr && config_.max_range > 0.0 &&
                                         (c.mean - *sensor_origin).norm() > config_.max_range;
                                }),
                 clusters.end());
  // Greedy association, nearest (track, cluster) pairs first; ties by track then cluster index.
  struct Pair {
    double distance;
    std::size_t track, cluster;
  };
  std::vector<Pair> pairs;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const TrackedObstacle& s = tracks_[k].state;
    const double dt = stamp - s.stamp;
    const Eigen::Vector2d predicted = s.position + s.velocity * dt;
    const double gate = config_.gate + config_.max_speed * dt;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const double d = (clusters[c].position - predicted).norm();
      if (d <= gate) pairs.push_back({d, k, c});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.track != b.track ? a.track < b.track : a.cluster < b.cluster;
  });
  std::vector<char> track_taken(tracks_.size(), 0), cluster_taken(clusters.size(), 0);
  for (const Pair& p : pairs) {
    if (track_taken[p.track] || cluster_taken[p.cluster]) continue;
    track_taken[p.track] = cluster_taken[p.cluster] = 1;
    Track& t = tracks_[p.track];
    t.samples.emplace_back(stamp, clusters[p.cluster].position);
    while (t.samples.size() > 2 && stamp - t.samples.front().first > config_.history) t.samples.pop_front();
    t.state.stamp = stamp;
    t.state.radius = clusters[p.cluster].radius;
    t.state.body_radius = clusters[p.cluster].body_radius;
    ++t.state.hits;
    Fit(&t);
  }
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (cluster_taken[c]) continue;
    Track t;
    t.state.id = next_id_++;
    t.state.position = t.first_position = clusters[c].position;
    t.state.radius = clusters[c].radius;
    t.state.body_radius = clusters[c].body_radius;
    t.state.stamp = stamp;
    t.state.hits = 1;
    t.samples.emplace_back(stamp, clusters[c].position);
    tracks_.push_back(std::move(t));
  }
}

bool MovingObstacleTracker::IsMoving(const Track& t) const {
  if (t.state.hits < config_.min_hits || t.samples.size() < 2) return false;
  if (t.samples.back().first - t.samples.front().first + 1e-9 < config_.min_history) return false;
  const double speed = t.state.velocity.norm();
  if (speed < config_.min_speed || speed > config_.max_speed) return false;
  if (t.fit_rms > config_.max_fit_residual) return false;
  return (t.state.position - t.first_position).norm() >= config_.min_travel;
}

std::vector<TrackedObstacle> MovingObstacleTracker::Moving() const {
  std::vector<TrackedObstacle> out;
  for (const Track& t : tracks_) {
    if (IsMoving(t)) out.push_back(t.state);
  }
  return out;
}

std::vector<TrackedObstacle> MovingObstacleTracker::Tracks() const {
  std::vector<TrackedObstacle> out;
  for (const Track& t : tracks_) out.push_back(t.state);
  return out;
}

}  // namespace bipednav::perception
