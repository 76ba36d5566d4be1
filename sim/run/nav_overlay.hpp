// Turns the navigator's state into render overlays with the paper's figure conventions:
// global-map obstacles black; local-map obstacles purple and inflated cells blue; the global path
// red; the TEB trajectory green; the travelled path purple; goals as red (current) and blue
// (others) circles; the odometry estimate as a red arrow beside the true pose; the path each
// moving obstacle follows as a dashed orange line (closed for `loop`); the start pose as a dark
// grey arrow on the floor. World frame.
#pragma once

#include <vector>

#include "nav/navigator/navigator.hpp"
#include "sim/render/figure_decor.hpp"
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

/// Dashes (one two-point polyline each) along the path of every moving obstacle.
std::vector<render::Polyline> MoverPaths(const Scenario& scenario);

inline constexpr render::Rgba kColorMoverPath{0.9F, 0.45F, 0.0F, 1.0F};
inline constexpr render::Rgba kColorStart{0.15F, 0.15F, 0.15F, 1.0F};

/// What BuildNavOverlay() draws and what the world's geoms are, in their colours, for a legend:
/// the navigation marks always, the world's kinds (other goals, mover paths, cylinders, boxes,
/// walls) only when `scenario` has them.
std::vector<render::LegendEntry> NavOverlayLegend(const Scenario& scenario);

}  // namespace bipednav::sim
