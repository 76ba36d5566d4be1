#include "sim/render/rgb_image.hpp"

#include <algorithm>
#include <cstring>

namespace bipednav::sim::render {

RgbImage::RgbImage(int w, int h, std::array<std::uint8_t, 3> fill) : width(w), height(h) {
  data.resize(ByteSize());
  for (std::size_t i = 0; i < data.size(); i += 3) {
    data[i] = fill[0];
    data[i + 1] = fill[1];
    data[i + 2] = fill[2];
  }
}

std::array<std::uint8_t, 3> RgbImage::At(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return {data[i], data[i + 1], data[i + 2]};
}

void RgbImage::Set(int x, int y, std::array<std::uint8_t, 3> rgb) {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  data[i] = rgb[0];
  data[i + 1] = rgb[1];
  data[i + 2] = rgb[2];
}

void FlipRowsInPlace(std::uint8_t* rgb, int width, int height) {
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  std::vector<std::uint8_t> tmp(row);
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = rgb + top * row;
    std::uint8_t* b = rgb + bottom * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

}  // namespace bipednav::sim::render
