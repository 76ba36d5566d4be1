// FigureStrip: tiles several snapshots (e.g. top-down views at t1, t2, …) side by side into one
// image, in the style of the paper's figure strips, and writes it as PNG.
//
// Layout: panels in reading order, `columns` per row (0 = all in one row), each in a cell of the
// largest panel's size (smaller panels centred), separated and framed by `gap_px` of `background`.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/render/rgb_image.hpp"

namespace bipednav::sim::render {

struct FigureStripConfig {
  int columns = 0;                                           // panels per row, 0 = one row
  int gap_px = 8;                                            // px between and around panels, >= 0
  std::array<std::uint8_t, 3> background = {255, 255, 255};  // gap colour (white)
};

/// Composes the strip; a non-empty `footer` (e.g. a legend) goes under the panels, left-aligned
/// after one more gap (the strip widens if the footer is wider). Errors on no panels, an empty
/// panel or a negative gap/columns.
Result<RgbImage> ComposeFigureStrip(const std::vector<RgbImage>& panels,
                                    const FigureStripConfig& config = {},
                                    const RgbImage& footer = {});

/// ComposeFigureStrip() then WritePng() (atomic).
Result<bool> WriteFigureStrip(const std::string& path, const std::vector<RgbImage>& panels,
                              const FigureStripConfig& config = {}, const RgbImage& footer = {});

}  // namespace bipednav::sim::render
