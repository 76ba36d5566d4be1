// One sensor observation as the costmaps consume it: obstacle points to mark and free-space
// points (ground) to clear towards, both seen from one sensor origin. Frame: odometry (metres);
// the maps project everything onto the x-y plane.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace bipednav::mapping {

struct Observation {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // sensor origin; clearing rays start here
  std::vector<Eigen::Vector3f> obstacles;  // mark their cell, clear the ray up to (excluding) it
  std::vector<Eigen::Vector3f> free_points;  // clear the ray up to and including their cell
};

}  // namespace bipednav::mapping
