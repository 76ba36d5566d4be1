#include "sim/render/offscreen_model.hpp"

#include <algorithm>

namespace bipednav::sim::render {

void EnsureOffscreenSize(mjModel* m, int width, int height) {
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, width);
  m->vis.global.offheight = std::max(m->vis.global.offheight, height);
}

void PrepareOffscreenModel(mjModel* m, int width, int height, const OffscreenQuality& quality) {
  EnsureOffscreenSize(m, width, height);
  m->vis.quality.offsamples = std::max(0, quality.multisamples);
  if (!quality.shadows) m->vis.quality.shadowsize = 0;
  if (quality.geom_slices > 0) m->vis.quality.numslices = quality.geom_slices;
  if (quality.geom_stacks > 0) m->vis.quality.numstacks = quality.geom_stacks;
  // Clip planes are znear/zfar times the model extent.
  const double extent = m->stat.extent > 0.0 ? m->stat.extent : 1.0;
  const double zfar_needed = quality.max_view_distance_m / extent;
  if (m->vis.map.zfar < zfar_needed) m->vis.map.zfar = static_cast<float>(zfar_needed);
}

}  // namespace bipednav::sim::render
