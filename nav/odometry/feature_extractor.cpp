#include "nav/odometry/feature_extractor.hpp"

#include <algorithm>
#include <cmath>

#include "nav/odometry/voxel_filter.hpp"

namespace bipednav::odometry {

Result<void> Validate(const FeatureExtractorConfig& c) {
  if (!(c.min_range >= 0.0) || !(c.max_range > c.min_range))
    return MakeError("FeatureExtractorConfig: need 0 <= min_range < max_range");
  if (c.half_window < 1 || c.sectors_per_ring < 1)
    return MakeError("FeatureExtractorConfig: half_window and sectors_per_ring must be >= 1");
  if (c.max_sharp_per_sector < 0 || c.max_less_sharp_per_sector < c.max_sharp_per_sector ||
      c.max_flat_per_sector < 0)
    return MakeError("FeatureExtractorConfig: need 0 <= max_sharp <= max_less_sharp, max_flat >= 0");
  if (!(c.edge_threshold > 0.0) || !(c.flat_threshold > 0.0) || c.flat_threshold > c.edge_threshold)
    return MakeError("FeatureExtractorConfig: need 0 < flat_threshold <= edge_threshold");
  if (!(c.occlusion_depth_ratio > 0.0) || !(c.parallel_cos > 0.0 && c.parallel_cos <= 1.0) ||
      !(c.time_gap_factor > 1.0))
    return MakeError("FeatureExtractorConfig: bad occlusion/parallel/time-gap parameters");
  if (!(c.ground.max_slope >= 0.0 && c.ground.max_slope < 1.5) || !(c.ground.azimuth_bin > 0.0))
    return MakeError("FeatureExtractorConfig: need 0 <= ground.max_slope < 1.5 rad, ground.azimuth_bin > 0");
  if (!(c.less_flat_voxel >= 0.0)) return MakeError("FeatureExtractorConfig: less_flat_voxel < 0");
  return {};
}

Result<FeatureExtractor> FeatureExtractor::Create(const FeatureExtractorConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return FeatureExtractor(c);
}

FeatureSet FeatureExtractor::Extract(const LidarSweep& sweep, ParallelFor* pool) const {
  const int rings = std::max(sweep.num_rings, 1);
  std::vector<std::vector<const LidarPoint*>> by_ring(static_cast<std::size_t>(rings));
  const float rmin2 = static_cast<float>(config_.min_range * config_.min_range);
  const float rmax2 = static_cast<float>(config_.max_range * config_.max_range);
  for (const LidarPoint& p : sweep.points) {
    const float r2 = p.position.squaredNorm();
    if (p.ring >= rings || !(r2 >= rmin2 && r2 <= rmax2)) continue;
    by_ring[p.ring].push_back(&p);
  }
  // Gravity up in the sensor frame, the base frame being upright.
  const Eigen::Vector3f up = (sweep.sensor_to_base.linear().transpose() * Eigen::Vector3d::UnitZ()).cast<float>();
  const std::vector<std::vector<char>> ground = LabelGround(by_ring, up, config_.ground, pool);
  std::vector<FeatureSet> per_ring(by_ring.size());
  const auto extract = [&](int begin, int end) {
    for (int r = begin; r < end; ++r) ExtractRing(by_ring[r], ground[r], &per_ring[r]);
  };
  if (pool) {
    pool->Run(rings, extract, /*min_size=*/2);
  } else {
    extract(0, rings);
  }
  FeatureSet out;
  const auto append = [](const FeatureCloud& from, FeatureCloud* to) { to->insert(to->end(), from.begin(), from.end()); };
  for (const FeatureSet& f : per_ring) {
    append(f.sharp, &out.sharp);
    append(f.less_sharp, &out.less_sharp);
    append(f.flat, &out.flat);
    append(f.less_flat, &out.less_flat);
  }
  out.less_flat = VoxelNearestToCentroid(out.less_flat, static_cast<float>(config_.less_flat_voxel));
  return out;
}

void FeatureExtractor::ExtractRing(const std::vector<const LidarPoint*>& ring, const std::vector<char>& ground,
                                   FeatureSet* out) const {
  const int n = static_cast<int>(ring.size());
  const int K = config_.half_window;
  if (n < 2 * K + 1) return;

  // Missing returns: a firing-time gap much larger than the ring's median step.
  std::vector<float> dts(static_cast<std::size_t>(n - 1));
  for (int i = 0; i + 1 < n; ++i) dts[i] = ring[i + 1]->time_in_sweep - ring[i]->time_in_sweep;
  std::vector<float> sorted = dts;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const float gap_dt = static_cast<float>(config_.time_gap_factor) * sorted[sorted.size() / 2];
  // broken[i]: no continuity between i and i+1.
  std::vector<char> broken(static_cast<std::size_t>(n), 0);
  for (int i = 0; i + 1 < n; ++i) broken[i] = dts[i] > gap_dt ? 1 : 0;
  broken[n - 1] = 1;

  std::vector<float> range(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) range[i] = ring[i]->position.norm();

  // picked: unusable as a feature (edge of ring, gap, occluded, parallel, or suppressed).
  std::vector<char> picked(static_cast<std::size_t>(n), 0);
  std::vector<float> curv(static_cast<std::size_t>(n), 0.0f);
  std::vector<int> gaps_prefix(static_cast<std::size_t>(n + 1), 0);
  for (int i = 0; i < n; ++i) gaps_prefix[i + 1] = gaps_prefix[i] + broken[i];
  // Window sums by prefix sums (double, so the differences stay exact to well below 1e-6 m).
  std::vector<Eigen::Vector3d> prefix(static_cast<std::size_t>(n + 1), Eigen::Vector3d::Zero());
  for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + ring[i]->position.cast<double>();
  for (int i = 0; i < n; ++i) {
    if (i < K || i >= n - K || gaps_prefix[i + K] - gaps_prefix[i - K] > 0) {
      picked[i] = 1;  // window leaves the ring or crosses a missing return
      continue;
    }
    const Eigen::Vector3f sum = (prefix[i + K + 1] - prefix[i - K]).cast<float>() -
                                static_cast<float>(2 * K + 1) * ring[i]->position;
    curv[i] = sum.norm() / (static_cast<float>(2 * K) * range[i]);
  }
  const float occl = static_cast<float>(config_.occlusion_depth_ratio);
  const float pcos = static_cast<float>(config_.parallel_cos);
  for (int i = 1; i + 1 < n; ++i) {
    if (!broken[i]) {
      const float r0 = range[i], r1 = range[i + 1];
      if (std::fabs(r0 - r1) > occl * std::min(r0, r1)) {
        if (r0 > r1) {
          for (int j = std::max(0, i - K); j <= i; ++j) picked[j] = 1;
        } else {
          for (int j = i + 1; j <= std::min(n - 1, i + 1 + K); ++j) picked[j] = 1;
        }
      }
    }
    if (broken[i - 1] || broken[i]) continue;
    const Eigen::Vector3f d = ring[i + 1]->position - ring[i - 1]->position;
    const float dn = d.norm();
    if (dn > 0.0f && std::fabs(d.dot(ring[i]->position)) > pcos * dn * range[i]) picked[i] = 1;
  }

  auto to_feature = [&](int i) {
    return FeaturePoint{ring[i]->position, ring[i]->ring, ring[i]->time_in_sweep};
  };
  auto suppress = [&](int i) {
    picked[i] = 1;
    for (int j = i + 1; j <= std::min(n - 1, i + K) && !broken[j - 1]; ++j) picked[j] = 1;
    for (int j = i - 1; j >= std::max(0, i - K) && !broken[j]; --j) picked[j] = 1;
  };
  std::vector<char> label(static_cast<std::size_t>(n), 0);  // 1 = edge, -1 = flat
  const float edge_t = static_cast<float>(config_.edge_threshold);
  const float flat_t = static_cast<float>(config_.flat_threshold);
  const int S = config_.sectors_per_ring;
  const std::vector<char> rejected = picked;  // guards only, before any suppression
  std::vector<int> order;
  for (int s = 0; s < S; ++s) {
    const int b = K + (n - 2 * K) * s / S;
    const int e = K + (n - 2 * K) * (s + 1) / S;
    if (e <= b) continue;
    const auto less = [&](int a, int c) { return curv[a] != curv[c] ? curv[a] < curv[c] : a < c; };
    // Edge candidates, strongest first.
    order.clear();
    for (int i = b; i < e; ++i)
      if (!picked[i] && !ground[static_cast<std::size_t>(i)] && curv[i] > edge_t) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](int a, int c) { return less(c, a); });
    int count = 0;
    for (const int i : order) {
      if (picked[i]) continue;
      ++count;
      if (count > config_.max_less_sharp_per_sector) break;
      if (count <= config_.max_sharp_per_sector) out->sharp.push_back(to_feature(i));
      out->less_sharp.push_back(to_feature(i));
      label[i] = 1;
      suppress(i);
    }
    // Planar candidates, flattest first; only the head of the order is needed, so it is sorted
    // in growing chunks.
    order.clear();
    for (int i = b; i < e; ++i)
      if (!picked[i] && curv[i] < flat_t) order.push_back(i);
    count = 0;
    std::size_t sorted_end = 0;
    for (std::size_t k = 0; k < order.size() && count < config_.max_flat_per_sector; ++k) {
      if (k == sorted_end) {
        const std::size_t next = std::min(order.size(), std::max<std::size_t>(2 * sorted_end, 32));
        std::partial_sort(order.begin() + static_cast<long>(sorted_end), order.begin() + static_cast<long>(next),
                          order.end(), less);
        sorted_end = next;
      }
      const int i = order[k];
      if (picked[i]) continue;
      ++count;
      out->flat.push_back(to_feature(i));
      label[i] = -1;
      suppress(i);
    }
    for (int i = b; i < e; ++i) {
      if (label[i] == -1 || (label[i] == 0 && !rejected[i] && curv[i] < flat_t))
        out->less_flat.push_back(to_feature(i));
    }
  }
}

}  // namespace bipednav::odometry
