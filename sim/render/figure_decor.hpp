// The marks that make a top-down figure readable: a scale bar (bottom-left of each panel) and a
// legend (a band under the strip) naming what each colour means, in the overlay's colours.
// Pixels: x right, y down from the top-left corner (image_decor.hpp).
#pragma once

#include <string>
#include <vector>

#include "sim/render/image_decor.hpp"

namespace bipednav::sim::render {

/// The legend's swatch for one kind of drawing.
enum class LegendMark {
  kSquare,  // filled square: map cells, obstacles
  kLine,    // a thick stroke: paths
  kDashed,  // a dashed stroke: the path a moving obstacle follows
  kRing,    // a square outline: goal rings
  kArrow,   // a stroke with a head: a pose estimate
};

struct LegendEntry {
  LegendMark mark = LegendMark::kSquare;
  Rgba color{0.0F, 0.0F, 0.0F, 1.0F};
  std::string label;
};

/// The scale bar's length (m): 1, 2 or 5 x 10^k, the largest of those not above `max_m` (> 0).
double NiceScaleLength(double max_m);

/// A scale bar in the bottom-left corner of a width x height panel showing `px_per_m` pixels per
/// metre on the ground: a white box holding a black bar of NiceScaleLength(20 % of the panel's
/// width in metres) and its length ("2 m", "50 cm"). Its height is ScaleBarHeight(metrics).
ImageDecor ScaleBar(double px_per_m, int width, int height, const TextMetrics& metrics);
int ScaleBarHeight(const TextMetrics& metrics);

/// The legend over `areas` side-by-side areas, each `area_width` px wide (one under each column
/// of panels, split by the strip's gaps): entries flow left to right through the first row of
/// every area, then the next row, never across an area's edge (an entry that does not fit in
/// the rest of one goes on in the next). Returns one set of marks per area, in that area's own
/// pixels, and sets `*height` to the band's height (px).
std::vector<ImageDecor> Legend(const std::vector<LegendEntry>& entries, int area_width, int areas,
                               const TextMetrics& metrics, int* height);

}  // namespace bipednav::sim::render
