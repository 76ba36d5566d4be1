#include "sim/sensors/ray_caster.hpp"

namespace bipednav::sim {

void RayCaster::CastFan(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& directions,
                        double max_range, std::vector<double>& ranges) {
  fan_.resize(directions.size());
  const Eigen::Vector3d origin = pose.translation();
  const Eigen::Matrix3d R = pose.linear();
  pool_.Run(static_cast<int>(directions.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) fan_[i] = Ray{origin, R * directions[i]};
  });
  Cast(fan_, max_range, ranges);
}

}  // namespace bipednav::sim
