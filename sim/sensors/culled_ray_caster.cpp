#include "sim/sensors/culled_ray_caster.hpp"

#include <algorithm>

#include "sim/sensors/sensor_geoms.hpp"

namespace bipednav::sim {

CulledRayCaster::CulledRayCaster(const mjModel* model, const mjData* data, int num_threads)
    : RayCaster(num_threads), model_(model), data_(data) {}

double CulledRayCaster::CastOne(const Ray& ray, double max_range) const {
  double best = max_range;
  bool hit = false;
  for (const Candidate& c : candidates_) {
    if (c.radius >= 0.0) {
      const Eigen::Vector3d oc = c.center - ray.origin;
      const double along = oc.dot(ray.direction);
      if (along + c.radius < 0.0 || along - c.radius > best) continue;           // behind, or beyond the best hit
      if (oc.squaredNorm() - along * along > c.radius * c.radius) continue;      // misses the sphere
    }
    const int g = c.geom;
    const double t = mju_rayGeom(data_->geom_xpos + 3 * g, data_->geom_xmat + 9 * g, model_->geom_size + 3 * g,
                                 ray.origin.data(), ray.direction.data(), model_->geom_type[g]);
    if (t >= 0.0 && t <= best) {
      best = t;
      hit = true;
    }
  }
  return hit ? best : kNoHit;
}

void CulledRayCaster::Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) {
  ranges.assign(rays.size(), kNoHit);
  if (rays.empty()) return;
  candidates_.clear();
  const Eigen::Vector3d origin = rays.front().origin;
  for (int g = 0; g < model_->ngeom; ++g) {
    if (!SensorVisible(model_, g)) continue;
    Candidate c{g, Eigen::Vector3d(data_->geom_xpos[3 * g], data_->geom_xpos[3 * g + 1], data_->geom_xpos[3 * g + 2]),
                model_->geom_type[g] == mjGEOM_PLANE ? -1.0 : model_->geom_rbound[g], 0.0};
    c.order = c.radius < 0.0 ? -1e18 : (c.center - origin).norm() - c.radius;  // planes first: cheap, and the floor bounds most rays
    candidates_.push_back(c);
  }
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    return a.order != b.order ? a.order < b.order : a.geom < b.geom;
  });
  pool().Run(static_cast<int>(rays.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) ranges[i] = CastOne(rays[i], max_range);
  });
}

}  // namespace bipednav::sim
