// RayCaster backend that culls by bounding spheres before MuJoCo's exact per-geom intersection
// (mju_rayGeom). Per batch it gathers the sensor-visible geoms (sensor_geoms.hpp: floor, walls,
// obstacles — primitives only), sorts them by distance from the batch's first origin, and per
// ray skips every geom whose bounding sphere the ray misses or that lies beyond the best hit so
// far. Cost grows linearly with the number of geoms.
// Same results as mj_ray on group 0 (tests/sim compares them); parallel over rays.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "sim/sensors/ray_caster.hpp"

namespace bipednav::sim {

class CulledRayCaster final : public RayCaster {
 public:
  /// `model` and `data` must outlive the caster; `num_threads` <= 0: all cores.
  CulledRayCaster(const mjModel* model, const mjData* data, int num_threads);
  void Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) override;

 private:
  struct Candidate {
    int geom;
    Eigen::Vector3d center;
    double radius;  // bounding sphere; < 0 for planes (never culled)
    double order;   // distance of the sphere from the batch origin
  };
  double CastOne(const Ray& ray, double max_range) const;

  const mjModel* model_;
  const mjData* data_;
  std::vector<Candidate> candidates_;
};

}  // namespace bipednav::sim
