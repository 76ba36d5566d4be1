// OsmesaContext: an off-screen OpenGL context through OSMesa (Mesa's software rasteriser), so the
// MuJoCo scene can be rendered with no display and no GPU.
//
// The context is RGBA with a 24-bit depth and an 8-bit stencil buffer, bound to a client-side
// colour buffer of width × height pixels, and is made current on the calling thread by Create().
// It must be current BEFORE mjr_makeContext() is called (MuJoCo loads its GL entry points then).
// MuJoCo renders into its own offscreen framebuffer object (mjFB_OFFSCREEN), so the client buffer
// only has to exist; it is kept at the frame size for simplicity.
//
// RAII: the destructor destroys the context. Move-only. One thread at a time; call MakeCurrent()
// before rendering when several contexts live in one thread.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav::sim::render {

struct OsmesaContextConfig {
  int width = 1280;  // px, > 0
  int height = 720;  // px, > 0
};

class OsmesaContext {
 public:
  /// Creates the context and buffer and makes them current. Errors name the failing OSMesa call.
  static Result<OsmesaContext> Create(const OsmesaContextConfig& config);

  OsmesaContext(OsmesaContext&& other) noexcept;
  OsmesaContext& operator=(OsmesaContext&& other) noexcept;
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  ~OsmesaContext();

  /// Binds this context and its buffer to the calling thread. False if OSMesa refuses.
  bool MakeCurrent();

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OsmesaContext() = default;
  void Release();

  void* context_ = nullptr;           // OSMesaContext, kept opaque so callers need no GL headers
  std::vector<std::uint8_t> buffer_;  // RGBA client buffer, width × height × 4
  int width_ = 0;
  int height_ = 0;
};

}  // namespace bipednav::sim::render
