#include "sim/render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <string>
#include <utility>

namespace bipednav::sim::render {

Result<OsmesaContext> OsmesaContext::Create(const OsmesaContextConfig& config) {
  if (config.width <= 0 || config.height <= 0) {
    return MakeError("OsmesaContext: width and height must be positive, got " +
                     std::to_string(config.width) + "x" + std::to_string(config.height));
  }
  OsmesaContext out;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (ctx == nullptr) {
    return MakeError("OsmesaContext: OSMesaCreateContextExt(RGBA, depth 24, stencil 8) failed");
  }
  out.context_ = ctx;
  out.width_ = config.width;
  out.height_ = config.height;
  out.buffer_.assign(static_cast<std::size_t>(config.width) * config.height * 4, 0);
  if (!out.MakeCurrent()) {
    return MakeError("OsmesaContext: OSMesaMakeCurrent failed for a " +
                     std::to_string(config.width) + "x" + std::to_string(config.height) +
                     " buffer");
  }
  return Result<OsmesaContext>(std::move(out));
}

OsmesaContext::OsmesaContext(OsmesaContext&& other) noexcept { *this = std::move(other); }

OsmesaContext& OsmesaContext::operator=(OsmesaContext&& other) noexcept {
  if (this != &other) {
    Release();
    context_ = std::exchange(other.context_, nullptr);
    buffer_ = std::move(other.buffer_);
    width_ = std::exchange(other.width_, 0);
    height_ = std::exchange(other.height_, 0);
  }
  return *this;
}

OsmesaContext::~OsmesaContext() { Release(); }

bool OsmesaContext::MakeCurrent() {
  if (context_ == nullptr) return false;
  return OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                           width_, height_) == GL_TRUE;
}

void OsmesaContext::Release() {
  if (context_ != nullptr) {
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
    context_ = nullptr;
  }
}

}  // namespace bipednav::sim::render
