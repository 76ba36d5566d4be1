#include "sim/sensors/lidar_sim.hpp"

#include <boost/random/normal_distribution.hpp>
#include <cmath>

#include "sim/sensors/noise_stream.hpp"
#include "sim/sensors/pose_interpolation.hpp"

namespace bipednav::sim {

Result<LidarSim> LidarSim::Create(const LidarConfig& c, const Eigen::Isometry3d& sensor_to_base, std::uint64_t seed) {
  if (c.num_rings < 1 || c.num_rings > 128) return MakeError("sensors.lidar.num_rings must be in [1, 128]");
  if (!(c.max_elevation_deg >= c.min_elevation_deg) || std::abs(c.min_elevation_deg) > 90.0 ||
      std::abs(c.max_elevation_deg) > 90.0) {
    return MakeError("sensors.lidar elevations must satisfy -90 <= min_elevation_deg <= max_elevation_deg <= 90");
  }
  if (!(c.azimuth_resolution_deg >= 0.05 && c.azimuth_resolution_deg <= 30.0)) {
    return MakeError("sensors.lidar.azimuth_resolution_deg must be in [0.05, 30]");
  }
  if (!(c.rate_hz > 0.0 && c.rate_hz <= 50.0)) return MakeError("sensors.lidar.rate_hz must be in (0, 50]");
  if (!(c.min_range >= 0.0 && c.max_range > c.min_range && std::isfinite(c.max_range))) {
    return MakeError("sensors.lidar ranges must satisfy 0 <= min_range < max_range");
  }
  if (!(c.range_noise_stddev >= 0.0 && c.range_noise_stddev < 1.0)) {
    return MakeError("sensors.lidar.range_noise_stddev must be in [0, 1)");
  }
  return LidarSim(c, sensor_to_base, seed);
}

LidarSim::LidarSim(const LidarConfig& c, const Eigen::Isometry3d& sensor_to_base, std::uint64_t seed)
    : config_(c), sensor_to_base_(sensor_to_base), seed_(seed) {
  columns_ = static_cast<int>(std::lround(360.0 / c.azimuth_resolution_deg));
  for (int col = 0; col < columns_; ++col) {
    const double az = -2.0 * M_PI * col / columns_;
    column_cos_.push_back(std::cos(az));
    column_sin_.push_back(std::sin(az));
  }
  for (int r = 0; r < c.num_rings; ++r) {
    const double step = c.num_rings > 1 ? (c.max_elevation_deg - c.min_elevation_deg) / (c.num_rings - 1) : 0.0;
    const double el = (c.min_elevation_deg + r * step) * M_PI / 180.0;
    ring_sin_.push_back(std::sin(el));
    ring_cos_.push_back(std::cos(el));
  }
  StartSweep(0.0);
}

void LidarSim::StartSweep(double stamp) {
  sweep_ = LidarSweep{};
  sweep_.stamp = stamp;
  sweep_.period = period();
  sweep_.num_rings = config_.num_rings;
  sweep_.sensor_to_base = sensor_to_base_;
  sweep_.points.reserve(static_cast<std::size_t>(columns_) * config_.num_rings);
  next_column_ = 0;
}

Eigen::Vector3d LidarSim::BeamDirection(int ring, int column) const {
  return Eigen::Vector3d(ring_cos_[ring] * column_cos_[column], ring_cos_[ring] * column_sin_[column], ring_sin_[ring]);
}

std::optional<LidarSweep> LidarSim::Advance(double t0, const Eigen::Isometry3d& pose0, double t1,
                                            const Eigen::Isometry3d& pose1, RayCaster& caster) {
  std::optional<LidarSweep> finished;
  const double column_dt = period() / columns_;
  const int rings = config_.num_rings;
  for (;;) {
    const double sweep_start = sweep_index_ * period();
    // columns of the current sweep firing up to t1
    int last = static_cast<int>(std::floor((t1 - sweep_start) / column_dt + 1e-9));
    if (last >= columns_) last = columns_ - 1;
    const int first = next_column_, count = std::max(0, last - first + 1);
    rays_.resize(static_cast<std::size_t>(count) * rings);
    caster.pool().Run(count, [&](int begin, int end) {
      for (int j = begin; j < end; ++j) {
        const int c = first + j;
        const double tf = sweep_start + c * column_dt;
        const double s = t1 > t0 ? std::clamp((tf - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
        const Eigen::Isometry3d pose = InterpolatePose(pose0, pose1, s);
        for (int r = 0; r < rings; ++r) rays_[r * count + j] = Ray{pose.translation(), pose.linear() * BeamDirection(r, c)};
      }
    });
    caster.Cast(rays_, config_.max_range, ranges_);
    // Noise per column from its own stream (noise_stream.hpp): columns run in parallel.
    points_.resize(rays_.size());
    kept_.assign(static_cast<std::size_t>(count), 0);
    caster.pool().Run(count, [&](int begin, int end) {
      for (int j = begin; j < end; ++j) {
        const int c = first + j;
        SplitMix64 rng(StreamSeed(seed_, static_cast<std::uint64_t>(sweep_index_), static_cast<std::uint64_t>(c)));
        boost::random::normal_distribution<double> unit(0.0, 1.0);
        const float tin = static_cast<float>(c * column_dt);
        int n = 0;
        for (int r = 0; r < rings; ++r) {
          const double hit = ranges_[r * count + j];
          if (hit == kNoHit) continue;
          const double range = hit + (config_.range_noise_stddev > 0.0 ? config_.range_noise_stddev * unit(rng) : 0.0);
          if (range < config_.min_range || range > config_.max_range) continue;
          points_[j * rings + n++] = LidarPoint{(range * BeamDirection(r, c)).cast<float>(), static_cast<std::uint16_t>(r), tin};
        }
        kept_[j] = n;
      }
    });
    for (int j = 0; j < count; ++j) {
      sweep_.points.insert(sweep_.points.end(), points_.begin() + j * rings, points_.begin() + j * rings + kept_[j]);
    }
    next_column_ = std::max(next_column_, last + 1);
    if (next_column_ < columns_) break;
    finished = std::move(sweep_);
    ++sweep_index_;
    StartSweep(sweep_index_ * period());
    if (sweep_index_ * period() > t1) break;
  }
  return finished;
}

}  // namespace bipednav::sim
