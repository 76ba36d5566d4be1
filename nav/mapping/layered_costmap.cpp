#include "nav/mapping/layered_costmap.hpp"

#include <algorithm>
#include <cstring>

#include "nav/mapping/grid_resample.hpp"

namespace bipednav::mapping {

LayeredCostmap::LayeredCostmap(const GridGeometry& geometry, std::uint8_t default_cost)
    : master_(geometry, default_cost), default_cost_(default_cost) {}

CostmapLayer* LayeredCostmap::AddLayer(std::unique_ptr<CostmapLayer> layer) {
  layer->MatchGeometry(master_.geometry);
  layers_.push_back(std::move(layer));
  return layers_.back().get();
}

void LayeredCostmap::SetGeometry(const GridGeometry& geometry) {
  if (!geometry_changed_) old_geometry_ = master_.geometry;  // keep the geometry last reported
  master_.cells = ResampleWorldFixed(master_.cells, master_.geometry, geometry, default_cost_);
  master_.geometry = geometry;
  geometry_changed_ = true;
  for (auto& layer : layers_) layer->MatchGeometry(geometry);
}

CellWindow LayeredCostmap::WindowOf(const WorldBounds& bounds) const {
  const GridGeometry& g = master_.geometry;
  if (bounds.empty()) return CellWindow{};
  const Cell lo = g.WorldToCellUnchecked(bounds.min_x, bounds.min_y);
  const Cell hi = g.WorldToCellUnchecked(bounds.max_x, bounds.max_y);
  CellWindow w{std::max(0, lo.i), std::max(0, lo.j), std::min(g.width - 1, hi.i), std::min(g.height - 1, hi.j)};
  return w.empty() ? CellWindow{} : w;
}

MapChange LayeredCostmap::Update(const Pose2D& robot) {
  WorldBounds bounds;
  for (auto& layer : layers_) layer->UpdateBounds(robot, &bounds);
  const GridGeometry& g = master_.geometry;
  const CellWindow window = geometry_changed_ ? CellWindow::Whole(g) : WindowOf(bounds);
  MapChange change;
  change.geometry_changed = geometry_changed_;
  if (geometry_changed_) change.old_geometry = old_geometry_;
  geometry_changed_ = false;
  last_window_ = window;
  if (window.empty()) return change;

  const std::size_t row = static_cast<std::size_t>(window.max_i - window.min_i + 1);
  const std::size_t rows = static_cast<std::size_t>(window.max_j - window.min_j + 1);
  before_.resize(row * rows);
  for (int j = window.min_j; j <= window.max_j; ++j) {
    std::uint8_t* cells = master_.cells.data() + g.Index(Cell{window.min_i, j});
    std::memcpy(before_.data() + static_cast<std::size_t>(j - window.min_j) * row, cells, row);
    std::memset(cells, default_cost_, row);
  }
  for (auto& layer : layers_) layer->UpdateCosts(&master_, window);
  for (int j = window.min_j; j <= window.max_j; ++j) {
    const std::uint8_t* now = master_.cells.data() + g.Index(Cell{window.min_i, j});
    const std::uint8_t* was = before_.data() + static_cast<std::size_t>(j - window.min_j) * row;
    for (std::size_t k = 0; k < row; ++k) {
      if (now[k] != was[k]) change.changed_cells.push_back(Cell{window.min_i + static_cast<int>(k), j});
    }
  }
  return change;
}

}  // namespace bipednav::mapping
