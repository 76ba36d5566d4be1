// ImageDecor: flat 2D marks drawn over a rendered frame in PIXELS (filled rectangles, then text
// lines), e.g. a figure's scale bar and legend. Pixel frame: x to the right, y DOWN from the
// top-left corner (the RgbImage convention); DrawImageDecor() converts to OpenGL's bottom-up
// viewport. Text uses MuJoCo's normal font (mjFONT_NORMAL) at the context's font scale; its size
// comes from TextMetrics, so layouts can be computed before drawing.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "sim/render/overlay_scene.hpp"

namespace bipednav::sim::render {

struct DecorRect {
  int x = 0, y = 0;           // px, top-left corner
  int width = 0, height = 0;  // px
  Rgba color{0.0F, 0.0F, 0.0F, 1.0F};
};

struct DecorText {
  int x = 0, y = 0;  // px, top-left corner of the text's line box (TextMetrics::line_height tall)
  std::string text;  // one line, printable ASCII
  Rgba color{0.0F, 0.0F, 0.0F, 1.0F};
};

struct ImageDecor {
  std::vector<DecorRect> rects;  // drawn first, in order
  std::vector<DecorText> texts;  // drawn over the rectangles
  bool empty() const { return rects.empty() && texts.empty(); }
  void Append(const ImageDecor& other);
};

/// Size of text in MuJoCo's normal font (from mjrContext::charWidth / charHeight).
struct TextMetrics {
  int line_height = 0;                // px
  std::array<int, 127> char_width{};  // px per ASCII code
  int Width(const std::string& text) const;
  static TextMetrics FromContext(const mjrContext& con);
};

/// Draws `decor` into the current framebuffer, whose drawn area is `width` x `height` px from its
/// bottom-left corner. Call after mjr_render().
void DrawImageDecor(const ImageDecor& decor, int width, int height, const mjrContext& con);

}  // namespace bipednav::sim::render
