// The world rectangle a picture of a scenario must show: the robot's start and every goal (each
// with the robot's footprint radius around it), every obstacle's footprint at every place it
// can be (static position, each waypoint of a moving one), and the room walls with their
// thickness. World frame, metres. The route actually walked is added by the figure itself.
#pragma once

#include "sim/render/camera_control.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

render::WorldBounds ScenarioExtent(const Scenario& scenario);

}  // namespace bipednav::sim
