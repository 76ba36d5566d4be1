// The sensor ray-casting backends and the one place that builds them (scenario/CLI parameter
// `sensors: {ray_backend: embree|culled|mujoco}`):
//   embree  Embree 3 BVH over exact analytic primitives, moving obstacles as instances, packets
//           of 16 rays; cost nearly flat in the number of obstacles (the default)
//   culled  bounding-sphere culling before MuJoCo's per-geom mju_rayGeom; linear in obstacles
//   mujoco  MuJoCo's mj_ray per ray (the reference); linear in geoms
// All three see the same geoms (sensor_geoms.hpp) and agree on every range within 1e-9 m.
#pragma once

#include <memory>
#include <string>

#include "nav/common/result.hpp"
#include "sim/sensors/ray_backend.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/world/world.hpp"

namespace bipednav::sim {

/// A caster over `world` (which must outlive it); `num_threads` <= 0: all cores.
Result<std::unique_ptr<RayCaster>> MakeRayCaster(RayBackend backend, const World& world, int num_threads);

}  // namespace bipednav::sim
