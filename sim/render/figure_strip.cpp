#include "sim/render/figure_strip.hpp"

#include <algorithm>
#include <cstring>

#include "sim/render/png_io.hpp"

namespace bipednav::sim::render {

namespace {

void Blit(const RgbImage& p, int x0, int y0, RgbImage* dst) {
  for (int y = 0; y < p.height; ++y) {
    std::memcpy(&dst->data[(static_cast<std::size_t>(y0 + y) * dst->width + x0) * 3],
                &p.data[static_cast<std::size_t>(y) * p.width * 3],
                static_cast<std::size_t>(p.width) * 3);
  }
}

}  // namespace

Result<RgbImage> ComposeFigureStrip(const std::vector<RgbImage>& panels,
                                    const FigureStripConfig& config, const RgbImage& footer) {
  if (panels.empty()) return MakeError("FigureStrip: no panels");
  if (config.gap_px < 0 || config.columns < 0) {
    return MakeError("FigureStrip: gap_px and columns must be >= 0");
  }
  int cell_w = 0;
  int cell_h = 0;
  for (const RgbImage& p : panels) {
    if (p.empty() || p.data.size() != p.ByteSize()) return MakeError("FigureStrip: empty panel");
    cell_w = std::max(cell_w, p.width);
    cell_h = std::max(cell_h, p.height);
  }
  const int n = static_cast<int>(panels.size());
  const int cols = config.columns == 0 ? n : std::min(config.columns, n);
  const int rows = (n + cols - 1) / cols;
  const int g = config.gap_px;
  if (!footer.empty() && footer.data.size() != footer.ByteSize()) {
    return MakeError("FigureStrip: inconsistent footer image");
  }
  const int panels_h = rows * cell_h + (rows + 1) * g;
  const int width = std::max(cols * cell_w + (cols + 1) * g, footer.empty() ? 0 : footer.width + 2 * g);
  const int height = panels_h + (footer.empty() ? 0 : footer.height + g);
  RgbImage strip(width, height, config.background);
  for (int k = 0; k < n; ++k) {
    const RgbImage& p = panels[static_cast<std::size_t>(k)];
    Blit(p, g + (k % cols) * (cell_w + g) + (cell_w - p.width) / 2,
         g + (k / cols) * (cell_h + g) + (cell_h - p.height) / 2, &strip);
  }
  if (!footer.empty()) Blit(footer, g, panels_h, &strip);
  return strip;
}

Result<bool> WriteFigureStrip(const std::string& path, const std::vector<RgbImage>& panels,
                              const FigureStripConfig& config, const RgbImage& footer) {
  Result<RgbImage> strip = ComposeFigureStrip(panels, config, footer);
  if (!strip.ok()) return MakeError(strip.error());
  return WritePng(path, strip.value());
}

}  // namespace bipednav::sim::render
