#include "sim/render/figure_decor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bipednav::sim::render {
namespace {

constexpr Rgba kWhite{1.0F, 1.0F, 1.0F, 1.0F};
constexpr Rgba kInk{0.0F, 0.0F, 0.0F, 1.0F};
constexpr int kPad = 6;       // px around and between marks
constexpr int kSwatch = 26;   // px, swatch width
constexpr int kStroke = 4;    // px, path strokes

std::string LengthText(double m) {
  char buf[32];
  if (m >= 1.0) {
    std::snprintf(buf, sizeof buf, "%g m", m);
  } else {
    std::snprintf(buf, sizeof buf, "%g cm", m * 100.0);
  }
  return buf;
}

// The swatch of one entry with its top-left corner at (x, y), in a line box `h` px tall.
void Swatch(const LegendEntry& e, int x, int y, int h, ImageDecor* d) {
  const int mid = y + h / 2;
  switch (e.mark) {
    case LegendMark::kSquare: {
      const int s = std::min(h, 14);
      d->rects.push_back({x + (kSwatch - s) / 2, mid - s / 2, s, s, e.color});
      break;
    }
    case LegendMark::kLine:
      d->rects.push_back({x, mid - kStroke / 2, kSwatch, kStroke, e.color});
      break;
    case LegendMark::kDashed:
      for (int k = 0; k < 3; ++k) d->rects.push_back({x + k * 10, mid - kStroke / 2, 6, kStroke, e.color});
      break;
    case LegendMark::kRing: {
      const int s = std::min(h, 14), x0 = x + (kSwatch - s) / 2, y0 = mid - s / 2, t = 3;
      d->rects.push_back({x0, y0, s, t, e.color});
      d->rects.push_back({x0, y0 + s - t, s, t, e.color});
      d->rects.push_back({x0, y0, t, s, e.color});
      d->rects.push_back({x0 + s - t, y0, t, s, e.color});
      break;
    }
    case LegendMark::kArrow:
      d->rects.push_back({x, mid - kStroke / 2, kSwatch - 8, kStroke, e.color});
      for (int k = 0; k < 4; ++k) {
        d->rects.push_back({x + kSwatch - 8 + 2 * k, mid - 6 + 2 * k, 2, 12 - 4 * k, e.color});
      }
      break;
  }
}

}  // namespace

double NiceScaleLength(double max_m) {
  if (!(max_m > 0.0)) return 0.0;
  const double decade = std::pow(10.0, std::floor(std::log10(max_m)));
  for (double f : {5.0, 2.0, 1.0}) {
    if (f * decade <= max_m * (1.0 + 1e-9)) return f * decade;
  }
  return decade;
}

int ScaleBarHeight(const TextMetrics& metrics) { return metrics.line_height + 10 + 2 * kPad; }

ImageDecor ScaleBar(double px_per_m, int width, int height, const TextMetrics& metrics) {
  ImageDecor d;
  if (!(px_per_m > 0.0) || width <= 0 || height <= 0) return d;
  const double length_m = NiceScaleLength(0.2 * width / px_per_m);
  const int bar = static_cast<int>(std::lround(length_m * px_per_m));
  const std::string text = LengthText(length_m);
  const int box_w = std::max(bar, metrics.Width(text)) + 2 * kPad;
  const int box_h = ScaleBarHeight(metrics);
  const int x0 = kPad, y0 = height - box_h - kPad;
  d.rects.push_back({x0, y0, box_w, box_h, kWhite});
  const int bar_y = y0 + kPad + metrics.line_height + 2;
  d.rects.push_back({x0 + kPad, bar_y, bar, 5, kInk});
  d.rects.push_back({x0 + kPad, bar_y - 4, 2, 9, kInk});  // end ticks
  d.rects.push_back({x0 + kPad + bar - 2, bar_y - 4, 2, 9, kInk});
  d.texts.push_back({x0 + kPad, y0 + kPad, text, kInk});
  return d;
}

std::vector<ImageDecor> Legend(const std::vector<LegendEntry>& entries, int area_width, int areas,
                               const TextMetrics& metrics, int* height) {
  std::vector<ImageDecor> out(static_cast<std::size_t>(std::max(1, areas)));
  const int line = std::max(metrics.line_height, 16);
  std::size_t area = 0;
  int x = kPad, y = kPad;
  for (const LegendEntry& e : entries) {
    const int w = kSwatch + kPad + metrics.Width(e.label) + 3 * kPad;
    if (x > kPad && x + w > area_width) {  // on in the next area, or the next row of the first
      x = kPad;
      if (++area == out.size()) {
        area = 0;
        y += line + kPad;
      }
    }
    Swatch(e, x, y, line, &out[area]);
    out[area].texts.push_back({x + kSwatch + kPad, y + (line - metrics.line_height) / 2, e.label, kInk});
    x += w;
  }
  if (height != nullptr) *height = entries.empty() ? 0 : y + line + kPad;
  return out;
}

}  // namespace bipednav::sim::render
