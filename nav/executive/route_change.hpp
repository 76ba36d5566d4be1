// Route comparison used to count "replans" for the metrics: how far a new global path strays
// from the previous one. World frame, metres.
#pragma once

#include <vector>

#include "nav/common/pose2d.hpp"

namespace bipednav::nav {

/// Largest distance from any pose of `path` (x, y only) to the polyline through `reference`.
/// 0 when `path` is empty; +infinity when `reference` is empty and `path` is not.
double MaxDeviationFromPolyline(const std::vector<Pose2D>& path,
                                const std::vector<Pose2D>& reference);

}  // namespace bipednav::nav
