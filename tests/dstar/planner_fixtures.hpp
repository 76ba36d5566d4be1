// Shared set-up for the D* Lite case tests: free grids, planners with a given snap distance and
// inflation weight, and cell-centre coordinates.
#pragma once

#include <gtest/gtest.h>

#include "nav/common/cost_grid.hpp"
#include "nav/planning/dstar/dstar_lite.hpp"

namespace bipednav::testing {

inline CostGrid FreeGrid(int w, int h, double res = 0.1, double ox = 0.0, double oy = 0.0) {
  GridGeometry g;
  g.resolution = res;
  g.origin_x = ox;
  g.origin_y = oy;
  g.width = w;
  g.height = h;
  return CostGrid(g, cost::kFree);
}

inline planning::DStarLite MakePlanner(double snap = 0.5, double weight = 2.0) {
  planning::DStarLiteConfig cfg;
  cfg.max_snap_distance = snap;
  cfg.cost.cost_travel_multiplier = weight;
  auto p = planning::DStarLite::Create(cfg);
  EXPECT_TRUE(p.ok());
  return std::move(p).value();
}

inline double Cx(const CostGrid& m, int i) { return m.geometry.CellCenterX(i); }
inline double Cy(const CostGrid& m, int j) { return m.geometry.CellCenterY(j); }

}  // namespace bipednav::testing
