// The names of the sensor ray-casting backends (scenario/CLI parameter
// `sensors: {ray_backend: embree|culled|mujoco}`); ray_caster_factory.hpp builds them. Header only,
// so the parameter table can name backends without linking the simulator.
#pragma once

#include <string>

#include "nav/common/result.hpp"

namespace bipednav::sim {

enum class RayBackend { kEmbree, kCulled, kMujoco };

inline const char* ToString(RayBackend backend) {
  switch (backend) {
    case RayBackend::kEmbree: return "embree";
    case RayBackend::kCulled: return "culled";
    case RayBackend::kMujoco: return "mujoco";
  }
  return "?";
}

/// "embree", "culled" or "mujoco".
inline Result<RayBackend> ParseRayBackend(const std::string& text) {
  for (RayBackend b : {RayBackend::kEmbree, RayBackend::kCulled, RayBackend::kMujoco}) {
    if (text == ToString(b)) return b;
  }
  return MakeError("expected embree, culled or mujoco, got '" + text + "'");
}

}  // namespace bipednav::sim
