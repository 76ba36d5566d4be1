// Visual settings of an mjModel that must be fixed BEFORE mjr_makeContext().
//
// MuJoCo sizes its offscreen framebuffer from m->vis.global.offwidth/offheight (the MJCF
// <visual><global offwidth offheight>, default 640×480) when the context is made, so a frame
// larger than that cannot be read back. These fields, and m->vis.quality / m->vis.map, only
// affect visualisation, never the physics; the renderer applies them to its own copy of the model.
#pragma once

#include <mujoco/mujoco.h>

namespace bipednav::sim::render {

/// Rendering-quality knobs. Defaults favour speed: OSMesa renders in software (llvmpipe), where
/// multisampling and the shadow pass each cost a large share of the frame time.
struct OffscreenQuality {
  int multisamples = 0;  // MSAA samples of the offscreen FBO (m->vis.quality.offsamples)
  bool shadows = false;  // shadow-map pass (mjRND_SHADOW); also sizes shadowsize
  int geom_slices =
      0;  // tessellation of built-in round shapes (vis.quality.numslices); 0 = model's
  int geom_stacks = 0;                 // likewise vis.quality.numstacks; 0 = model's
  double max_view_distance_m = 200.0;  // far clip plane is raised to at least this (m), so a
                                       // top-down camera over a large room is never clipped
};

/// Grows m->vis.global.offwidth/offheight to at least width × height (never shrinks them).
void EnsureOffscreenSize(mjModel* m, int width, int height);

/// EnsureOffscreenSize() plus the quality settings above (offsamples, shadowsize, zfar,
/// numslices/numstacks).
void PrepareOffscreenModel(mjModel* m, int width, int height, const OffscreenQuality& quality);

}  // namespace bipednav::sim::render
