// Per-ring LOAM feature extraction by local curvature (Zhang & Singh 2014, Sec. V-A, Eq. 1).
//
// For point i of a ring with its K neighbours on either side (consecutive in firing time),
//   c_i = | sum_{j != i} (p_j - p_i) | / (2K |p_i|)
// i.e. LOAM's Eq. (1) normalised by range so the thresholds do not depend on distance.
// Guards (as in LOAM): points whose window crosses a missing return (a time gap) get no
// curvature; at a depth discontinuity the K+1 points on the far (occluded) side are rejected;
// points whose beam is nearly parallel to the local surface are rejected. Each ring is split into
// `sectors_per_ring` equal index ranges and at most max_* features are chosen per sector, and
// choosing a feature suppresses its K neighbours, which spreads features over the sweep.
// With `ground.enabled`, ground returns (ground_label.hpp) are never edge candidates.
// Frame: the input sweep's sensor frame; the features keep their ring and firing time.
#pragma once

#include "nav/common/parallel_for.hpp"
#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "nav/odometry/feature_set.hpp"
#include "nav/odometry/ground_label.hpp"

namespace bipednav::odometry {

struct FeatureExtractorConfig {
  double min_range = 0.3;               // m; closer returns (the robot itself) are ignored
  double max_range = 60.0;              // m
  int half_window = 5;                  // K, neighbours on each side for the curvature
  int sectors_per_ring = 6;             // LOAM: 6
  int max_sharp_per_sector = 2;         // LOAM: 2
  int max_less_sharp_per_sector = 20;   // LOAM: 20
  int max_flat_per_sector = 8;          // LOAM: 4
  double edge_threshold = 0.004;        // c above which a point may be an edge (dimensionless)
  double flat_threshold = 0.002;        // c below which a point may be planar
  double occlusion_depth_ratio = 0.1;   // |r_i - r_i+1| > ratio * min(r) marks an occlusion
  double parallel_cos = 0.985;          // |cos(beam, local surface)| above this: rejected (~80 deg)
  double time_gap_factor = 2.5;         // dt > factor * median dt within a ring: missing returns
  double less_flat_voxel = 0.15;        // m, voxel leaf for the less-flat set (LOAM: 0.2)
  GroundLabelConfig ground;             // ground returns: planar candidates only
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const FeatureExtractorConfig& config);

class FeatureExtractor {
 public:
  static Result<FeatureExtractor> Create(const FeatureExtractorConfig& config);

  /// Extracts the features of one sweep (points must be ordered by firing time within a ring).
  /// With a pool the rings are extracted on its threads; the result is the same (rings are
  /// independent and concatenated in ring order).
  FeatureSet Extract(const LidarSweep& sweep, ParallelFor* pool = nullptr) const;

  const FeatureExtractorConfig& config() const { return config_; }

 private:
  explicit FeatureExtractor(const FeatureExtractorConfig& c) : config_(c) {}
  void ExtractRing(const std::vector<const LidarPoint*>& ring, const std::vector<char>& ground, FeatureSet* out) const;

  FeatureExtractorConfig config_;
};

}  // namespace bipednav::odometry
