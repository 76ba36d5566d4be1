#include "sim/render/figure_layout.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::sim::render {
namespace {

int Even(double v) { return 2 * static_cast<int>(std::lround(0.5 * v)); }

}  // namespace

PanelSize PanelSizeFor(double world_width_m, double world_height_m, const PanelSizing& sizing) {
  const double aspect = world_width_m > 0.0 && world_height_m > 0.0 ? world_width_m / world_height_m : 1.0;
  const double lo = sizing.min_side_px, hi = sizing.max_side_px;
  const double w = std::clamp(std::sqrt(sizing.area_px * aspect), lo, hi);
  const double h = std::clamp(w / aspect, lo, hi);
  return {Even(std::clamp(h * aspect, lo, hi)), Even(h)};
}

int StripColumnsFor(int n, int panel_width, int panel_height, double target_aspect) {
  if (n <= 1 || panel_width <= 0 || panel_height <= 0) return 1;
  int best = n;
  double best_score = 1e300;
  for (int cols = n; cols >= 1; --cols) {
    if (n % cols != 0) continue;  // full rows only: no empty cells
    const int rows = (n + cols - 1) / cols;
    const double aspect = static_cast<double>(cols * panel_width) / (rows * panel_height);
    const double score = std::abs(std::log(aspect / target_aspect));
    if (score < best_score - 1e-9) {
      best = cols;
      best_score = score;
    }
  }
  return best;
}

}  // namespace bipednav::sim::render
