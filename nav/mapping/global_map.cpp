#include "nav/mapping/global_map.hpp"

#include <algorithm>
#include <cmath>

#include "nav/mapping/grid_resample.hpp"

namespace bipednav::mapping {

Result<void> Validate(const GlobalMapConfig& c) {
  if (!(c.resolution > 0.0)) return MakeError("GlobalMapConfig: resolution must be > 0");
  if (!(c.width > 0.0 && c.height > 0.0)) return MakeError("GlobalMapConfig: width and height must be > 0");
  if (!(c.grow_margin >= 0.0)) return MakeError("GlobalMapConfig: grow_margin must be >= 0");
  if (!(c.max_size >= c.width && c.max_size >= c.height)) {
    return MakeError("GlobalMapConfig: max_size must be >= width and height");
  }
  return {};
}

Result<GlobalMap> GlobalMap::Create(const GlobalMapConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  auto obstacle = ObstacleLayer::Create(c.obstacle);
  if (!obstacle) return MakeError(obstacle.error());
  const GridGeometry g = LatticeGeometry(c.resolution, c.origin_x + 0.5 * c.resolution, c.origin_y + 0.5 * c.resolution,
                                         c.origin_x + c.width - 0.5 * c.resolution,
                                         c.origin_y + c.height - 0.5 * c.resolution);
  auto costmap = std::make_unique<LayeredCostmap>(g, cost::kFree);
  auto* obstacle_ptr = static_cast<ObstacleLayer*>(costmap->AddLayer(std::move(obstacle.value())));
  if (c.inflate) {
    auto inflation = InflationLayer::Create(c.inflation);
    if (!inflation) return MakeError(inflation.error());
    costmap->AddLayer(std::move(inflation.value()));
  }
  return GlobalMap(c, std::move(costmap), obstacle_ptr);
}

void GlobalMap::NeedRoom(double x, double y) { needed_.Expand(x, y); }

void GlobalMap::AddObservation(const Observation& observation) {
  const double ox = observation.origin.x();
  const double oy = observation.origin.y();
  NeedRoom(ox, oy);
  const double reach2 = std::pow(std::max(config_.obstacle.raytrace_max_range, config_.obstacle.obstacle_max_range), 2);
  auto need = [&](const std::vector<Eigen::Vector3f>& pts) {
    for (const Eigen::Vector3f& p : pts) {
      const double dx = p.x() - ox;
      const double dy = p.y() - oy;
      if (dx * dx + dy * dy <= reach2) NeedRoom(p.x(), p.y());
    }
  };
  need(observation.obstacles);
  need(observation.free_points);
  obstacle_->AddObservation(observation);
}

MapChange GlobalMap::Update(const Pose2D& robot) {
  NeedRoom(robot.x, robot.y);
  const GridGeometry& g = geometry();
  const double min_x = g.origin_x;
  const double min_y = g.origin_y;
  const double max_x = g.origin_x + g.width * g.resolution;
  const double max_y = g.origin_y + g.height * g.resolution;
  // Grow only when something comes within half the margin of an edge (hysteresis).
  const double trigger = 0.5 * config_.grow_margin;
  if (!needed_.empty() && (needed_.min_x < min_x + trigger || needed_.min_y < min_y + trigger ||
                           needed_.max_x > max_x - trigger || needed_.max_y > max_y - trigger)) {
    double nx0 = std::min(min_x, needed_.min_x - config_.grow_margin);
    double ny0 = std::min(min_y, needed_.min_y - config_.grow_margin);
    double nx1 = std::max(max_x, needed_.max_x + config_.grow_margin);
    double ny1 = std::max(max_y, needed_.max_y + config_.grow_margin);
    // Never beyond max_size: keep the part nearest the robot.
    auto limit = [&](double* lo, double* hi, double centre) {
      if (*hi - *lo <= config_.max_size) return;
      *lo = std::max(*lo, centre - 0.5 * config_.max_size);
      *hi = std::min(*hi, *lo + config_.max_size);
    };
    limit(&nx0, &nx1, robot.x);
    limit(&ny0, &ny1, robot.y);
    costmap_->SetGeometry(LatticeGeometry(g.resolution, nx0 + 0.5 * g.resolution, ny0 + 0.5 * g.resolution,
                                          nx1 - 0.5 * g.resolution, ny1 - 0.5 * g.resolution));
  }
  needed_ = WorldBounds{};
  return costmap_->Update(robot);
}

}  // namespace bipednav::mapping
