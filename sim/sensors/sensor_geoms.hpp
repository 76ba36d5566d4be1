// Which geoms the simulated sensors see: mj_ray's own rule (MuJoCo 2.2.2 engine_ray.c) with only
// geom group 0 enabled. A geom is visible when it is not transparent (alpha 0 of its material,
// or of its rgba without a material) and it is in group 0 (floor, walls, obstacles); planes and
// height fields are seen whatever their group, as mj_ray does. The robot's geoms live in groups
// 1 and 2, so a sensor never sees its own robot. Every ray backend uses this rule.
#pragma once

#include <mujoco/mujoco.h>

namespace bipednav::sim {

/// The geom group sensors see (floor, walls, obstacles).
constexpr int kSensorGeomGroup = 0;

inline bool SensorVisible(const mjModel* m, int geom) {
  const int mat = m->geom_matid[geom];
  if (mat < 0 ? m->geom_rgba[4 * geom + 3] == 0.0f : m->mat_rgba[4 * mat + 3] == 0.0f) return false;
  const int type = m->geom_type[geom];
  return type == mjGEOM_PLANE || type == mjGEOM_HFIELD || m->geom_group[geom] == kSensorGeomGroup;
}

}  // namespace bipednav::sim
