#include "nav/mapping/inflation_layer.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::mapping {

std::uint8_t InflationCost(double d, const InflationLayerConfig& c) {
  constexpr double kEps = 1e-9;  // so that d = 11 cells x 0.05 m counts as 0.55 m
  if (d <= 0.0) return cost::kLethal;
  if (d <= c.robot_radius + kEps) return cost::kInscribed;
  if (d > c.inflation_radius + kEps) return cost::kFree;
  const double v = 252.0 * std::exp(-c.cost_scaling_factor * (d - c.robot_radius));
  return static_cast<std::uint8_t>(std::clamp(std::floor(v), 0.0, 252.0));
}

Result<void> Validate(const InflationLayerConfig& c) {
  if (!(c.robot_radius >= 0.0)) return MakeError("InflationLayerConfig: robot_radius must be >= 0");
  if (!(c.inflation_radius >= c.robot_radius)) {
    return MakeError("InflationLayerConfig: inflation_radius must be >= robot_radius");
  }
  if (!(c.cost_scaling_factor > 0.0)) return MakeError("InflationLayerConfig: cost_scaling_factor must be > 0");
  return {};
}

Result<std::unique_ptr<InflationLayer>> InflationLayer::Create(const InflationLayerConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return std::unique_ptr<InflationLayer>(new InflationLayer(c));
}

void InflationLayer::MatchGeometry(const GridGeometry& geometry) {
  if (geometry.resolution == resolution_ && !kernel_.empty()) return;
  resolution_ = geometry.resolution;
  radius_cells_ = static_cast<int>(std::ceil(config_.inflation_radius / resolution_));
  kernel_.clear();
  for (int dj = -radius_cells_; dj <= radius_cells_; ++dj) {
    for (int di = -radius_cells_; di <= radius_cells_; ++di) {
      if (di == 0 && dj == 0) continue;
      const std::uint8_t c = InflationCost(std::hypot(di, dj) * resolution_, config_);
      if (c != cost::kFree) kernel_.push_back(KernelCell{di, dj, c});
    }
  }
}

void InflationLayer::UpdateBounds(const Pose2D& /*robot*/, WorldBounds* bounds) {
  if (bounds->empty()) return;
  const double r = config_.inflation_radius;
  bounds->Expand(bounds->min_x - r, bounds->min_y - r);
  bounds->Expand(bounds->max_x + r, bounds->max_y + r);
}

void InflationLayer::UpdateCosts(CostGrid* master, const CellWindow& window) {
  const GridGeometry& g = master->geometry;
  std::vector<std::uint8_t>& m = master->cells;
  // Lethal cells that can influence the window lie within radius_cells_ of it.
  const int i0 = std::max(0, window.min_i - radius_cells_);
  const int i1 = std::min(g.width - 1, window.max_i + radius_cells_);
  const int j0 = std::max(0, window.min_j - radius_cells_);
  const int j1 = std::min(g.height - 1, window.max_j + radius_cells_);
  const int w = g.width;
  boundary_.clear();
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const int k = j * w + i;
      if (m[static_cast<std::size_t>(k)] != cost::kLethal) continue;
      const bool interior = (i == 0 || m[static_cast<std::size_t>(k - 1)] == cost::kLethal) &&
                            (i == w - 1 || m[static_cast<std::size_t>(k + 1)] == cost::kLethal) &&
                            (j == 0 || m[static_cast<std::size_t>(k - w)] == cost::kLethal) &&
                            (j == g.height - 1 || m[static_cast<std::size_t>(k + w)] == cost::kLethal);
      if (!interior) boundary_.push_back(k);
    }
  }
  for (const int k : boundary_) {
    const int ci = k % w;
    const int cj = k / w;
    for (const KernelCell& kc : kernel_) {
      const int i = ci + kc.di;
      const int j = cj + kc.dj;
      if (i < window.min_i || i > window.max_i || j < window.min_j || j > window.max_j) continue;
      std::uint8_t& v = m[static_cast<std::size_t>(j * w + i)];
      if (v == cost::kNoInformation) {
        if (kc.cost >= cost::kInscribed) v = kc.cost;
      } else if (kc.cost > v) {
        v = kc.cost;
      }
    }
  }
}

}  // namespace bipednav::mapping
