#include "nav/perception/ransac_ground_segmenter.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

namespace bipednav::perception {

int RansacIterations(double alpha, double epsilon) {
  const double u3 = std::pow(1.0 - epsilon, 3.0);  // probability that 3 samples are all inliers
  if (u3 >= 1.0) return 1;                          // ε = 0: one sample suffices
  const double n = std::log(1.0 - alpha) / std::log(1.0 - u3);
  if (!std::isfinite(n)) return 1;
  return std::max(1, static_cast<int>(std::lround(n)));
}

std::optional<Plane> PlaneFromPoints(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  Eigen::Vector3f n = (b - a).cross(c - a);
  const float scale = (b - a).norm() * (c - a).norm();
  const float len = n.norm();
  if (!(scale > 0.0f) || len < 1e-6f * scale) return std::nullopt;  // collinear or repeated
  n /= len;
  if (n.z() < 0.0f) n = -n;
  Plane p;
  p.normal = n;
  p.d = -n.dot(a);
  return p;
}

PlaneScore ScorePlane(const PointList& points, const Plane& plane, double threshold) {
  const float th = static_cast<float>(threshold);
  std::size_t count = 0;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (const Eigen::Vector3f& p : points) {
    const float dist = std::fabs(plane.Distance(p));
    if (dist < th) {
      ++count;
      sum += dist;
      sum_sq += static_cast<double>(dist) * dist;
    }
  }
  PlaneScore s;
  s.inliers = count;
  if (count > 0) {
    const double mean = sum / static_cast<double>(count);
    s.inlier_stddev = std::sqrt(std::max(0.0, sum_sq / static_cast<double>(count) - mean * mean));
  }
  return s;
}

std::optional<Plane> RefitPlane(const PointList& points, const Plane& plane, double threshold) {
  const float th = static_cast<float>(threshold);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (const Eigen::Vector3f& p : points) {
    if (std::fabs(plane.Distance(p)) < th) {
      sum += p.cast<double>();
      ++count;
    }
  }
  if (count < 3) return std::nullopt;
  const Eigen::Vector3d centroid = sum / static_cast<double>(count);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3f& p : points) {
    if (std::fabs(plane.Distance(p)) < th) {
      const Eigen::Vector3d q = p.cast<double>() - centroid;
      scatter.noalias() += q * q.transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);  // eigenvalues ascending
  if (eig.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev(1) > 1e-9 * std::max(1.0, ev(2)))) return std::nullopt;  // collinear: no unique plane
  Eigen::Vector3d n = eig.eigenvectors().col(0).normalized();
  if (n.z() < 0.0) n = -n;
  Plane refined;
  refined.normal = n.cast<float>();
  refined.d = static_cast<float>(-n.dot(centroid));
  return refined;
}

bool IsBetterPlane(const PlaneScore& a, const PlaneScore& b) {
  if (a.inliers != b.inliers) return a.inliers > b.inliers;
  return a.inlier_stddev < b.inlier_stddev;
}

std::optional<std::size_t> SelectBestPlane(const PointList& points, const std::vector<Plane>& hypotheses,
                                           double threshold, PlaneScore* best_score) {
  std::optional<std::size_t> best;
  PlaneScore best_s;
  for (std::size_t k = 0; k < hypotheses.size(); ++k) {
    const PlaneScore s = ScorePlane(points, hypotheses[k], threshold);
    if (!best || IsBetterPlane(s, best_s)) {
      best = k;
      best_s = s;
    }
  }
  if (best && best_score != nullptr) *best_score = best_s;
  return best;
}

Result<void> Validate(const GroundSegmenterConfig& c) {
  if (!(c.alpha > 0.0 && c.alpha < 1.0)) return MakeError("GroundSegmenterConfig: alpha must be in (0, 1)");
  if (!(c.epsilon >= 0.0 && c.epsilon < 1.0)) return MakeError("GroundSegmenterConfig: epsilon must be in [0, 1)");
  if (!(c.distance_threshold > 0.0)) return MakeError("GroundSegmenterConfig: distance_threshold must be > 0");
  if (!(c.max_ground_tilt >= 0.0 && c.max_ground_tilt < M_PI / 2)) {
    return MakeError("GroundSegmenterConfig: max_ground_tilt must be in [0, pi/2)");
  }
  if (!(c.max_ground_offset > 0.0)) return MakeError("GroundSegmenterConfig: max_ground_offset must be > 0");
  if (c.max_iterations < 1) return MakeError("GroundSegmenterConfig: max_iterations must be >= 1");
  if (c.min_ground_inliers < 3) return MakeError("GroundSegmenterConfig: min_ground_inliers must be >= 3");
  if (c.refine_iterations < 0) return MakeError("GroundSegmenterConfig: refine_iterations must be >= 0");
  return {};
}

Result<RansacGroundSegmenter> RansacGroundSegmenter::Create(const GroundSegmenterConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return RansacGroundSegmenter(c);
}

RansacGroundSegmenter::RansacGroundSegmenter(const GroundSegmenterConfig& config)
    : config_(config),
      iterations_(std::min(config.max_iterations, RansacIterations(config.alpha, config.epsilon))),
      min_normal_z_(static_cast<float>(std::cos(config.max_ground_tilt))),
      rng_(config.seed) {}

bool RansacGroundSegmenter::IsGroundCandidate(const Plane& plane, const Eigen::Vector3f& centroid) const {
  if (plane.normal.z() < min_normal_z_) return false;
  return std::fabs(static_cast<double>(centroid.z()) - config_.ground_z) <= config_.max_ground_offset;
}

void RansacGroundSegmenter::Label(const PointList& points, GroundSegmentation* out) const {
  const float th = static_cast<float>(config_.distance_threshold);
  const float gz = static_cast<float>(config_.ground_z);
  out->labels.assign(points.size(), kObstacle);
  out->ground.reserve(points.size());
  out->obstacles.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3f& p = points[k];
    const float signed_dist = out->plane_found ? out->plane.Distance(p) : p.z() - gz;
    if (std::fabs(signed_dist) < th) {
      out->labels[k] = kGround;
      out->ground.push_back(p);
    } else if (signed_dist < 0.0f && !config_.below_ground_is_obstacle) {
      out->labels[k] = kBelowGround;
      ++out->below_ground;
    } else {
      out->obstacles.push_back(p);
    }
  }
}

GroundSegmentation RansacGroundSegmenter::Segment(const PointList& points) {
  GroundSegmentation out;
  const std::size_t n = points.size();
  if (n >= 3) {
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    PlaneScore best_score;
    for (int it = 0; it < iterations_; ++it) {
      ++out.hypotheses;
      const std::size_t a = pick(rng_);
      std::size_t b = pick(rng_);
      std::size_t c = pick(rng_);
      if (a == b || a == c || b == c) continue;
      const std::optional<Plane> plane = PlaneFromPoints(points[a], points[b], points[c]);
      if (!plane) continue;
      if (!IsGroundCandidate(*plane, (points[a] + points[b] + points[c]) / 3.0f)) continue;
      const PlaneScore s = ScorePlane(points, *plane, config_.distance_threshold);
      if (s.inliers < static_cast<std::size_t>(config_.min_ground_inliers)) continue;
      if (!out.plane_found || IsBetterPlane(s, best_score)) {
        out.plane_found = true;
        out.plane = *plane;
        best_score = s;
      }
    }
    for (int k = 0; out.plane_found && k < config_.refine_iterations; ++k) {
      const std::optional<Plane> refined = RefitPlane(points, out.plane, config_.distance_threshold);
      if (!refined || refined->normal.z() < min_normal_z_) break;
      const PlaneScore s = ScorePlane(points, *refined, config_.distance_threshold);
      if (s.inliers < static_cast<std::size_t>(config_.min_ground_inliers)) break;
      out.plane = *refined;
      best_score = s;
    }
    out.score = best_score;
  }
  Label(points, &out);
  return out;
}

}  // namespace bipednav::perception
