// The chase camera's ClearDistance (chase_camera.hpp) from MuJoCo ray casts against the world's
// group-0 geoms (floor, walls, obstacles: what the sensors see, sim/sensors), so the robot's own
// geoms never count as an obstruction. One ray per call, on the calling thread.
#pragma once

#include <mujoco/mujoco.h>

#include "sim/render/chase_camera.hpp"

namespace bipednav::sim::render {

/// `model` and `data` must outlive every use of the returned function.
ClearDistance RayCastClearance(const mjModel* model, const mjData* data);

}  // namespace bipednav::sim::render
