#include "nav/planning/teb/homotopy.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bipednav::planning {

namespace {

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Closest point of a polyline to q: arc length s, point, unit tangent.
struct PathProjection {
  double s = 0.0, dist = 1e300;
  Eigen::Vector2d point = Eigen::Vector2d::Zero(), tangent = Eigen::Vector2d::UnitX();
};

PathProjection Project(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& q) {
  PathProjection best;
  double s0 = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d d = path[i + 1] - path[i];
    const double len = d.norm();
    if (len < 1e-9) continue;
    const double u = std::clamp((q - path[i]).dot(d) / (len * len), 0.0, 1.0);
    const Eigen::Vector2d p = path[i] + u * d;
    const double dist = (q - p).norm();
    if (dist < best.dist) best = {s0 + u * len, dist, p, d / len};
    s0 += len;
  }
  if (path.size() == 1) best = {0.0, (q - path[0]).norm(), path[0], Eigen::Vector2d::UnitX()};
  return best;
}

std::vector<double> ArcLengths(const std::vector<Eigen::Vector2d>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + (path[i] - path[i - 1]).norm();
  return s;
}

}  // namespace

double PolylineClearance(const std::vector<Eigen::Vector2d>& path, const ObstacleList& obstacles) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d d = path[i + 1] - path[i];
    const int pieces = std::max(1, static_cast<int>(std::ceil(d.norm() / 0.05)));
    for (int p = 0; p <= pieces; ++p) {
      const Eigen::Vector2d q = path[i] + d * (static_cast<double>(p) / pieces);
      for (const TebObstacle& o : obstacles) {
        if (!o.IsDynamic()) best = std::min(best, (q - o.position).norm() - o.radius);
      }
    }
  }
  return best;
}

std::vector<ObstacleCluster> ClusterObstacles(const ObstacleList& obstacles, double link_dist) {
  const int n = static_cast<int>(obstacles.size());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double gap = (obstacles[i].position - obstacles[j].position).norm() -
                         obstacles[i].radius - obstacles[j].radius;
      if (gap < link_dist) parent[Find(parent, j)] = Find(parent, i);
    }
  }
  std::vector<ObstacleCluster> clusters;
  std::vector<int> slot(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const int r = Find(parent, i);
    if (slot[r] < 0) {
      slot[r] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[slot[r]].members.push_back(i);
  }
  for (ObstacleCluster& c : clusters) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int m : c.members) sum += obstacles[m].position;
    c.centroid = sum / static_cast<double>(c.members.size());
  }
  return clusters;
}

HomotopySignature WindingSignature(const std::vector<Eigen::Vector2d>& path,
                                   const std::vector<ObstacleCluster>& clusters) {
  HomotopySignature sig(clusters.size(), 0.0);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    double w = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Eigen::Vector2d a = path[i] - clusters[c].centroid;
      const Eigen::Vector2d b = path[i + 1] - clusters[c].centroid;
      w += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    sig[c] = w;
  }
  return sig;
}

bool SameHomotopyClass(const HomotopySignature& a, const HomotopySignature& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i] - b[i]) >= M_PI) return false;
  }
  return true;
}

std::vector<std::vector<Eigen::Vector2d>> CandidatePaths(
    const std::vector<Eigen::Vector2d>& reference, const ObstacleList& obstacles,
    const std::vector<ObstacleCluster>& clusters, const TebConfig& c) {
  std::vector<std::vector<Eigen::Vector2d>> out{reference};
  std::vector<HomotopySignature> sigs{WindingSignature(reference, clusters)};
  if (reference.size() < 2) return out;
  // Clusters near the reference, nearest first (ties by index).
  struct Near { double dist; std::size_t index; };
  std::vector<Near> near;
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    double d = 1e300;
    for (int m : clusters[i].members) {
      d = std::min(d, Project(reference, obstacles[m].position).dist - obstacles[m].radius);
    }
    if (d < c.homotopy_obstacle_dist) near.push_back({d, i});
  }
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) {
    return a.dist < b.dist || (a.dist == b.dist && a.index < b.index);
  });
  const std::vector<double> s_ref = ArcLengths(reference);
  const double clearance = c.min_obstacle_dist + c.penalty_epsilon + 0.1;
  for (const Near& nc : near) {
    const ObstacleCluster& cl = clusters[nc.index];
    const PathProjection pr = Project(reference, cl.centroid);
    const Eigen::Vector2d normal(-pr.tangent.y(), pr.tangent.x());  // left of the path
    double left = -1e300, right = 1e300, along_min = 1e300, along_max = -1e300;
    for (int m : cl.members) {
      const Eigen::Vector2d d = obstacles[m].position - pr.point;
      left = std::max(left, d.dot(normal) + obstacles[m].radius);
      right = std::min(right, d.dot(normal) - obstacles[m].radius);
      along_min = std::min(along_min, d.dot(pr.tangent) - obstacles[m].radius);
      along_max = std::max(along_max, d.dot(pr.tangent) + obstacles[m].radius);
    }
    const Eigen::Vector2d base = pr.point + pr.tangent * (0.5 * (along_min + along_max));
    for (const double offset : {left + clearance, right - clearance}) {
      const Eigen::Vector2d wp = base + normal * offset;
      const double s_before = pr.s + along_min - clearance;  // keep the reference up to here
      const double s_after = pr.s + along_max + clearance;   // and again from here
      std::vector<Eigen::Vector2d> path{reference.front()};
      for (std::size_t i = 1; i + 1 < reference.size(); ++i) {
        if (s_ref[i] < s_before) {
          path.push_back(reference[i]);
        }
      }
      path.push_back(wp);
      for (std::size_t i = 1; i + 1 < reference.size(); ++i) {
        if (s_ref[i] > s_after) {
          path.push_back(reference[i]);
        }
      }
      path.push_back(reference.back());
      const HomotopySignature sig = WindingSignature(path, clusters);
      std::size_t same = out.size();
      for (std::size_t i = 0; i < sigs.size() && same == out.size(); ++i) {
        if (SameHomotopyClass(sigs[i], sig)) same = i;
      }
      if (same < out.size()) {
        // Same class as an earlier path: keep the detour instead if that one cuts through
        // obstacles (e.g. the reference running straight through this cluster).
        if (PolylineClearance(out[same], obstacles) < c.min_obstacle_dist &&
            PolylineClearance(path, obstacles) > PolylineClearance(out[same], obstacles)) {
          out[same] = std::move(path);
        }
        continue;
      }
      if (static_cast<int>(out.size()) >= c.max_number_classes) return out;
      out.push_back(std::move(path));
      sigs.push_back(sig);
    }
  }
  return out;
}

}  // namespace bipednav::planning
