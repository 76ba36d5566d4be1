// Simulated spinning LiDAR (Velodyne VLP-16 by default), ray-cast in the world.
//
// Geometry: ring r (0 = lowest) has elevation min_elevation + r * (max - min) / (rings - 1);
// column c of a sweep fires at time stamp + c * period / columns with azimuth
// -2*pi*c/columns (the head spins clockwise seen from above, as a Velodyne's does), beam
// direction in the sensor frame (cos el cos az, cos el sin az, sin el).
// A sweep takes `period` seconds while the robot moves: each column is cast from the sensor
// pose interpolated at its firing time, and its points are expressed in the sensor frame at that
// instant (so the sweep is skewed exactly as a real one). Range noise: Gaussian, stddev
// range_noise_stddev (VLP-16 accuracy +-3 cm), each column of each sweep drawing from its own
// stream (noise_stream.hpp), so columns are processed on the ray caster's threads and the same
// seed gives the same sweep. Returns under min_range or beyond max_range are dropped. The rays of a
// block of columns are cast ring by ring (neighbouring azimuths of one ring next to each other),
// so a ray packet holds nearly parallel rays that meet the same obstacles.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "sim/sensors/ray_caster.hpp"

namespace bipednav::sim {

struct LidarConfig {
  bool enabled = true;
  int num_rings = 16;
  double min_elevation_deg = -15.0;
  double max_elevation_deg = 15.0;
  double azimuth_resolution_deg = 0.2;  // 1800 columns per sweep
  double rate_hz = 10.0;                // sweeps per second
  double min_range = 0.4;               // m
  double max_range = 100.0;             // m
  double range_noise_stddev = 0.015;    // m
};

class LidarSim {
 public:
  static Result<LidarSim> Create(const LidarConfig& config, const Eigen::Isometry3d& sensor_to_base,
                                 std::uint64_t seed);

  /// Casts every column firing in (t0, t1], the sensor moving from pose0 to pose1 (world frame)
  /// over that interval. Returns a sweep when one completes.
  std::optional<LidarSweep> Advance(double t0, const Eigen::Isometry3d& pose0, double t1,
                                    const Eigen::Isometry3d& pose1, RayCaster& caster);

  int columns() const { return columns_; }
  double period() const { return 1.0 / config_.rate_hz; }
  /// Unit beam direction in the sensor frame.
  Eigen::Vector3d BeamDirection(int ring, int column) const;
  const LidarConfig& config() const { return config_; }

 private:
  LidarSim(const LidarConfig& config, const Eigen::Isometry3d& sensor_to_base, std::uint64_t seed);
  void StartSweep(double stamp);

  LidarConfig config_;
  Eigen::Isometry3d sensor_to_base_;
  int columns_ = 0;
  std::vector<double> ring_sin_, ring_cos_;      // per ring: elevation
  std::vector<double> column_cos_, column_sin_;  // per column: azimuth
  std::uint64_t seed_;
  LidarSweep sweep_;
  long sweep_index_ = 0;  // sweeps start at sweep_index_ * period
  int next_column_ = 0;
  std::vector<Ray> rays_;           // per ring, this call's columns consecutive (scratch)
  std::vector<double> ranges_;
  std::vector<LidarPoint> points_;  // per column: its kept points first
  std::vector<int> kept_;
};

}  // namespace bipednav::sim
