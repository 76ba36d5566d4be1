// RANSAC ground segmentation exactly as the paper describes it (Sec. II-B; docs/architecture.md):
//   * a hypothesis is the plane through 3 randomly sampled points;
//   * D_i = |n · p_i + d| is the point-plane distance of point i (unit normal n);
//   * points with D_i < D_threshold (`distance_threshold`) are the hypothesis' inliers;
//   * the number of hypotheses is N = round( log(1 − α) / log(1 − (1 − ε)^3) ), α the wanted
//     probability that at least one sample is outlier-free and ε = 1 − u the outlier ratio
//     (u = inlier probability);
//   * the chosen plane has the most inliers; on a tie, the smallest standard deviation of the
//     inlier distances D_i (population std-dev of the unsigned distances);
//   * inliers of the chosen plane are ground, all other points are obstacles.
// Additions for a walking robot (documented rules, not in the paper):
//   * a hypothesis whose normal makes an angle > max_ground_tilt with odom +z is not ground
//     (walls, box sides) and is skipped, as is one whose 3 sample points' mean height differs
//     from the expected ground height `ground_z` by more than max_ground_offset (box tops);
//     degenerate (collinear) samples are skipped too; skipped samples still count towards N;
//   * if no hypothesis survives with at least min_ground_inliers inliers (empty, tiny or
//     walls-only clouds), the fallback rule labels as ground exactly the points with
//     |z − ground_z| < distance_threshold and everything else as obstacle;
//   * the chosen plane is refined (LO-RANSAC): refine_iterations times, the least-squares plane
//     through its inliers (centroid + smallest principal axis) replaces it, provided it still
//     passes the tilt rule. A 3-point plane is only as good as its 3 noisy samples: with an
//     8 cm band and far-range depth noise the raw winner can be tilted by 3-4° and offset by
//     up to 10 cm, which labels far floor points obstacles; the refit removes that. 0 disables;
//   * points more than distance_threshold *below* the ground (plane, or ground_z in the fallback)
//     are reflections/noise, the same class the pass-through filter removes: they are labelled
//     kBelowGround and left out of both outputs, unless below_ground_is_obstacle (the paper's
//     literal "every outlier is an obstacle") is set.
// Frame: the odometry frame (z up); clouds come from CloudFilter. The RNG is a std::mt19937_64
// seeded from the config and advanced by every Segment() call (deterministic sequence).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "nav/common/result.hpp"
#include "nav/perception/point_types.hpp"

namespace bipednav::perception {

struct GroundSegmenterConfig {
  // D_threshold, m. The paper's is 4 cm; the simulated D430's noise grows as 0.0036 z^2 (3 cm at
  // the 2.9 m crop), so a 4 cm band labels a fifth of the far floor points obstacles. 8 cm keeps
  // false marks rare and still catches anything a biped could trip over.
  double distance_threshold = 0.08;
  double alpha = 0.99;               // α, success probability (paper: 0.90 ... 0.99), in (0, 1)
  double epsilon = 0.5;              // ε = 1 − u, expected outlier ratio, in [0, 1)
  int max_iterations = 1000;         // cap on N (N grows without bound as ε → 1)
  double max_ground_tilt = 0.26;     // rad (≈ 15°), max angle of the ground normal to +z
  double ground_z = 0.0;             // m, expected ground height in the odometry frame
  double max_ground_offset = 0.25;   // m, see the hypothesis rule above
  int min_ground_inliers = 10;       // fewer inliers: no ground plane, fallback rule
  int refine_iterations = 3;         // least-squares refits of the chosen plane; 0: paper's plane
  bool below_ground_is_obstacle = false;  // true: the paper's literal outlier rule
  std::uint64_t seed = 1;            // RNG seed
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const GroundSegmenterConfig& config);

/// N = round(log(1 − α) / log(1 − (1 − ε)^3)), at least 1. Requires α in (0,1), ε in [0,1).
int RansacIterations(double alpha, double epsilon);

/// Plane n · p + d = 0 with unit normal n pointing up (n.z() >= 0).
struct Plane {
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  float d = 0.0f;
  float Distance(const Eigen::Vector3f& p) const { return normal.dot(p) + d; }  // signed, m
};

/// Plane through three points (normal flipped to point up); nullopt if they are (nearly) collinear.
std::optional<Plane> PlaneFromPoints(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c);

struct PlaneScore {
  std::size_t inliers = 0;
  double inlier_stddev = 0.0;  // population std-dev of the inliers' D_i, m
};

/// Counts the points with D_i < threshold and the std-dev of their D_i.
PlaneScore ScorePlane(const PointList& points, const Plane& plane, double threshold);

/// The paper's choice rule: more inliers wins; equal counts → the smaller std-dev wins.
bool IsBetterPlane(const PlaneScore& a, const PlaneScore& b);

/// Least-squares plane (total least squares: through the centroid, normal along the smallest
/// principal axis, pointing up) through the points with |D_i| < threshold of `plane`;
/// nullopt when fewer than 3 such points or they are (nearly) collinear.
std::optional<Plane> RefitPlane(const PointList& points, const Plane& plane, double threshold);

/// Index of the best hypothesis by IsBetterPlane (first one on a full tie); nullopt if empty.
std::optional<std::size_t> SelectBestPlane(const PointList& points, const std::vector<Plane>& hypotheses,
                                           double threshold, PlaneScore* best_score = nullptr);

/// Per-point labels of GroundSegmentation::labels.
enum PointLabel : std::uint8_t { kObstacle = 0, kGround = 1, kBelowGround = 2 };

struct GroundSegmentation {
  std::vector<std::uint8_t> labels;     // PointLabel per input point, aligned with the input
  PointList ground;                     // odom frame
  PointList obstacles;                  // odom frame
  std::size_t below_ground = 0;         // points labelled kBelowGround (in neither list)
  bool plane_found = false;             // false: the fallback rule labelled the points
  Plane plane;                          // valid when plane_found
  PlaneScore score;                     // valid when plane_found
  int hypotheses = 0;                   // samples drawn (N, or 0 for clouds of < 3 points)
};

class RansacGroundSegmenter {
 public:
  /// Validates α in (0,1), ε in [0,1), thresholds > 0, 0 <= tilt < π/2, max_iterations >= 1,
  /// refine_iterations >= 0.
  static Result<RansacGroundSegmenter> Create(const GroundSegmenterConfig& config);

  /// Splits an odometry-frame cloud into ground and obstacles.
  GroundSegmentation Segment(const PointList& points);

  /// Whether a hypothesis may be ground (tilt and height rules above).
  bool IsGroundCandidate(const Plane& plane, const Eigen::Vector3f& sample_centroid) const;

  int iterations() const { return iterations_; }  // N from (α, ε), capped by max_iterations
  const GroundSegmenterConfig& config() const { return config_; }

 private:
  explicit RansacGroundSegmenter(const GroundSegmenterConfig& config);
  void Label(const PointList& points, GroundSegmentation* out) const;

  GroundSegmenterConfig config_;
  int iterations_ = 1;
  float min_normal_z_ = 1.0f;
  std::mt19937_64 rng_;
};

}  // namespace bipednav::perception
