// Turns the navigator's state into render overlays with the paper's figure conventions:
// global-map obstacles black; local-map obstacles purple and inflated cells blue; the global path
// red; the TEB trajectory green; the travelled path purple; goals as red (current) and blue
// (others) circles; the odometry estimate as a red arrow beside the true pose. World frame.
#pragma once

#include <vector>

#include "nav/navigator/navigator.hpp"
#include "sim/render/overlay_scene.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

struct OverlayInputs {
  const nav::Navigator& navigator;
  const Scenario& scenario;
  int goal_index;                                 // current goal, -1 none
  const std::vector<Eigen::Vector2d>& travelled;  // true planar path so far
};

render::OverlayScene BuildNavOverlay(const OverlayInputs& in);

}  // namespace bipednav::sim
