#include "nav/mapping/local_map.hpp"

#include <cmath>

namespace bipednav::mapping {

namespace {
int CellsAlong(double metres, double resolution) { return static_cast<int>(std::lround(metres / resolution)); }
}  // namespace

Result<void> Validate(const LocalMapConfig& c) {
  if (!(c.resolution > 0.0)) return MakeError("LocalMapConfig: resolution must be > 0");
  if (CellsAlong(c.width, c.resolution) < 2 || CellsAlong(c.height, c.resolution) < 2) {
    return MakeError("LocalMapConfig: width and height must be at least 2 cells");
  }
  return {};
}

Result<LocalMap> LocalMap::Create(const LocalMapConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  auto obstacle = ObstacleLayer::Create(c.obstacle);
  if (!obstacle) return MakeError(obstacle.error());
  auto inflation = InflationLayer::Create(c.inflation);
  if (!inflation) return MakeError(inflation.error());
  LocalMap probe(c, nullptr, nullptr);
  auto costmap = std::make_unique<LayeredCostmap>(probe.WindowAt(0.0, 0.0), c.obstacle.unknown_cost);
  auto* obstacle_ptr = static_cast<ObstacleLayer*>(costmap->AddLayer(std::move(obstacle.value())));
  costmap->AddLayer(std::move(inflation.value()));
  return LocalMap(c, std::move(costmap), obstacle_ptr);
}

GridGeometry LocalMap::WindowAt(double x, double y) const {
  GridGeometry g;
  g.resolution = config_.resolution;
  g.width = CellsAlong(config_.width, config_.resolution);
  g.height = CellsAlong(config_.height, config_.resolution);
  const long ci = std::lround(x / g.resolution) - g.width / 2;
  const long cj = std::lround(y / g.resolution) - g.height / 2;
  g.origin_x = static_cast<double>(ci) * g.resolution;
  g.origin_y = static_cast<double>(cj) * g.resolution;
  return g;
}

void LocalMap::AddObservation(const Observation& observation) { obstacle_->AddObservation(observation); }

MapChange LocalMap::Update(const Pose2D& robot) {
  const GridGeometry target = WindowAt(robot.x, robot.y);
  const GridGeometry& g = geometry();
  if (std::lround((target.origin_x - g.origin_x) / g.resolution) != 0 ||
      std::lround((target.origin_y - g.origin_y) / g.resolution) != 0) {
    costmap_->SetGeometry(target);
  }
  return costmap_->Update(robot);
}

}  // namespace bipednav::mapping
