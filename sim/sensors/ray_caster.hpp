// A batch ray-casting backend: rays in, ranges out. Sensors only talk to this interface, so a
// faster backend (e.g. one with spatial acceleration) can replace the MuJoCo one.
// Frames/units: origins and directions in the world frame; directions are unit vectors; ranges
// in metres, kNoHit where nothing is hit within max_range.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace bipednav::sim {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit length
};

constexpr double kNoHit = -1.0;

class RayCaster {
 public:
  virtual ~RayCaster() = default;
  /// Fills ranges[i] with the distance to the first hit of rays[i], or kNoHit. `ranges` is resized.
  virtual void Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) = 0;
};

}  // namespace bipednav::sim
