#include "nav/executive/route_change.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bipednav::nav {
namespace {

double PointSegmentDistance(const Pose2D& p, const Pose2D& a, const Pose2D& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

double MaxDeviationFromPolyline(const std::vector<Pose2D>& path,
                                const std::vector<Pose2D>& reference) {
  if (path.empty()) return 0.0;
  if (reference.empty()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (const Pose2D& p : path) {
    double best = Distance(p, reference.front());
    for (size_t i = 1; i < reference.size(); ++i) {
      best = std::min(best, PointSegmentDistance(p, reference[i - 1], reference[i]));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace bipednav::nav
