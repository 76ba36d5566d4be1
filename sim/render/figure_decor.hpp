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

/// The legend laid out in rows within `width` px (entries flow left to right, wrapping); returns
/// the marks and sets `*height` to the band's height (px).
ImageDecor Legend(const std::vector<LegendEntry>& entries, int width, const TextMetrics& metrics,
                  int* height);

}  // namespace bipednav::sim::render
