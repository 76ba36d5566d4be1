// RgbImage: an 8-bit RGB raster, the one image type of the render module.
//
// Layout: row-major, TOP row first (image convention, unlike OpenGL's bottom-up read-back),
// 3 bytes per pixel (R, G, B), no row padding: byte of channel c at (x, y) is
// data[(y * width + x) * 3 + c]. x grows to the right, y grows downwards; both in pixels.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace bipednav::sim::render {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> data;  // width * height * 3 bytes, top row first

  RgbImage() = default;
  /// A width × height image filled with one colour.
  RgbImage(int w, int h, std::array<std::uint8_t, 3> fill = {0, 0, 0});

  bool empty() const { return width <= 0 || height <= 0; }
  std::size_t ByteSize() const { return static_cast<std::size_t>(width) * height * 3; }
  std::array<std::uint8_t, 3> At(int x, int y) const;
  void Set(int x, int y, std::array<std::uint8_t, 3> rgb);
};

/// Reverses the row order of a packed RGB buffer in place (bottom-up <-> top-down).
void FlipRowsInPlace(std::uint8_t* rgb, int width, int height);

}  // namespace bipednav::sim::render
