// PNG files through libpng: 8-bit RGB images (rgb_image.hpp layout) to and from disk.
#pragma once

#include <string>

#include "nav/common/result.hpp"
#include "sim/render/rgb_image.hpp"

namespace bipednav::sim::render {

/// Writes `image` as an 8-bit RGB, non-interlaced PNG, atomically (temp file + rename). Returns
/// true, or an error naming the file.
Result<bool> WritePng(const std::string& path, const RgbImage& image);

/// Reads a PNG of any colour type/bit depth, converted to 8-bit RGB (alpha dropped, palette and
/// grey expanded, 16-bit reduced).
Result<RgbImage> ReadPng(const std::string& path);

}  // namespace bipednav::sim::render
