// A batch ray-casting backend: rays in, ranges out. Sensors only talk to this interface, so the
// backends (ray_caster_factory.hpp) are interchangeable.
// Frames/units: origins and directions in the world frame; directions are unit vectors; ranges
// in metres, kNoHit where nothing is hit within max_range.
// Every backend owns the sensor simulation's worker threads (pool()): it casts on them, and the
// sensors run their own per-row or per-column work on them between casts (deterministically:
// each index is computed on its own, whichever thread takes it; parallel_for.hpp).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "nav/common/parallel_for.hpp"

namespace bipednav::sim {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit length
};

constexpr double kNoHit = -1.0;

class RayCaster {
 public:
  /// `num_threads` <= 0: all cores.
  explicit RayCaster(int num_threads) : pool_(num_threads) {}
  virtual ~RayCaster() = default;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Fills ranges[i] with the distance to the first hit of rays[i], or kNoHit. `ranges` is resized.
  virtual void Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) = 0;
  /// The same for rays from one pose (a camera): origin pose.translation(), direction
  /// pose.linear() * directions[i]. By default builds the rays (in parallel) and calls Cast().
  virtual void CastFan(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& directions, double max_range,
                       std::vector<double>& ranges);
  ParallelFor& pool() { return pool_; }

 private:
  ParallelFor pool_;
  std::vector<Ray> fan_;  // CastFan's rays
};

}  // namespace bipednav::sim
