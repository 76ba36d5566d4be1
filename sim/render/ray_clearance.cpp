#include "sim/render/ray_clearance.hpp"

#include <memory>
#include <vector>

#include "sim/sensors/mujoco_ray_caster.hpp"

namespace bipednav::sim::render {

ClearDistance RayCastClearance(const mjModel* model, const mjData* data) {
  auto caster = std::make_shared<MujocoRayCaster>(model, data, 1);
  return [caster](const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) {
    std::vector<double> range;
    caster->Cast({Ray{origin, direction}}, max_range, range);
    return range[0] == kNoHit ? max_range : range[0];
  };
}

}  // namespace bipednav::sim::render
