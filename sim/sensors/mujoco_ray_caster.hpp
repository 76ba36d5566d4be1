// RayCaster backend on MuJoCo 2.2.2's mj_ray, parallel over rays on a fixed thread pool.
// Only the geoms of sensor_geoms.hpp are hit (mj_ray with group 0 enabled), so a sensor never
// sees its own robot. mj_ray only reads the model and data, so concurrent calls on disjoint rays
// are safe; results are independent of thread timing.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sensor_geoms.hpp"

namespace bipednav::sim {

class MujocoRayCaster final : public RayCaster {
 public:
  /// `model` and `data` must outlive the caster; `num_threads` <= 0: all cores.
  MujocoRayCaster(const mjModel* model, const mjData* data, int num_threads);
  void Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) override;

 private:
  const mjModel* model_;
  const mjData* data_;
};

}  // namespace bipednav::sim
