#include "sim/sensors/mujoco_ray_caster.hpp"

namespace bipednav::sim {

MujocoRayCaster::MujocoRayCaster(const mjModel* model, const mjData* data, int num_threads)
    : RayCaster(num_threads), model_(model), data_(data) {}

void MujocoRayCaster::Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) {
  ranges.assign(rays.size(), kNoHit);
  mjtByte groups[mjNGROUP] = {0};
  groups[kSensorGeomGroup] = 1;
  pool().Run(static_cast<int>(rays.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      int geom = -1;
      const double r = mj_ray(model_, data_, rays[i].origin.data(), rays[i].direction.data(), groups, 1, -1, &geom);
      ranges[i] = (geom >= 0 && r >= 0.0 && r <= max_range) ? r : kNoHit;
    }
  });
}

}  // namespace bipednav::sim
