#include "sim/render/image_decor.hpp"

#include <GL/osmesa.h>

namespace bipednav::sim::render {

void ImageDecor::Append(const ImageDecor& other) {
  rects.insert(rects.end(), other.rects.begin(), other.rects.end());
  texts.insert(texts.end(), other.texts.begin(), other.texts.end());
}

int TextMetrics::Width(const std::string& text) const {
  int w = 0;
  for (char c : text) {
    const int code = static_cast<unsigned char>(c);
    if (code < 127) w += char_width[static_cast<std::size_t>(code)];
  }
  return w;
}

TextMetrics TextMetrics::FromContext(const mjrContext& con) {
  TextMetrics m;
  m.line_height = con.charHeight;
  for (int i = 0; i < 127; ++i) m.char_width[static_cast<std::size_t>(i)] = con.charWidth[i];
  return m;
}

void DrawImageDecor(const ImageDecor& decor, int width, int height, const mjrContext& con) {
  for (const DecorRect& r : decor.rects) {
    if (r.width <= 0 || r.height <= 0) continue;
    const mjrRect rect = {r.x, height - r.y - r.height, r.width, r.height};
    mjr_rectangle(rect, r.color[0], r.color[1], r.color[2], r.color[3]);
  }
  if (decor.texts.empty()) return;
  // mjr_text places text in coordinates relative to the current viewport; its anchor is the
  // left end of the baseline-ish bottom of the line box.
  glViewport(0, 0, width, height);
  for (const DecorText& t : decor.texts) {
    const float x = static_cast<float>(t.x) / static_cast<float>(width);
    const float y = static_cast<float>(height - t.y - con.charHeight) / static_cast<float>(height);
    mjr_text(mjFONT_NORMAL, t.text.c_str(), &con, x, y, t.color[0], t.color[1], t.color[2]);
  }
}

}  // namespace bipednav::sim::render
