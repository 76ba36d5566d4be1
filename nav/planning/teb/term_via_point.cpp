#include "nav/planning/teb/term_via_point.hpp"

namespace bipednav::planning {

std::vector<ViaPointPair> AttachViaPoints(const Band& band, const std::vector<Eigen::Vector2d>& via) {
  std::vector<ViaPointPair> pairs;
  if (band.NumPoses() < 3) return pairs;
  for (const Eigen::Vector2d& q : via) {
    int best = 1;
    double best_d = (band.Position(1) - q).squaredNorm();
    for (int k = 2; k + 1 < band.NumPoses(); ++k) {
      const double d = (band.Position(k) - q).squaredNorm();
      if (d < best_d) { best_d = d; best = k; }
    }
    pairs.push_back({best, q});
  }
  return pairs;
}

std::vector<Eigen::Vector2d> SampleViaPoints(const std::vector<Eigen::Vector2d>& polyline, double sep) {
  std::vector<Eigen::Vector2d> out;
  if (sep <= 0.0 || polyline.size() < 2) return out;
  double next = sep;
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d d = polyline[i + 1] - polyline[i];
    const double len = d.norm();
    while (len > 0.0 && next <= s + len) {
      out.push_back(polyline[i] + d * ((next - s) / len));
      next += sep;
    }
    s += len;
  }
  if (!out.empty() && (out.back() - polyline.back()).norm() < 0.5 * sep) out.pop_back();
  return out;
}

double ViaPointTerm::Evaluate(const Band& band, const BandKinematics& /*kin*/, Eigen::VectorXd* grad) const {
  double f = 0.0;
  for (const ViaPointPair& pr : pairs) {
    const Eigen::Vector2d e = band.Position(pr.pose) - pr.point;
    f += weight * e.squaredNorm();
    if (grad) grad->segment<2>(4 * pr.pose) += 2.0 * weight * e;
  }
  return f;
}

}  // namespace bipednav::planning
