#include "nav/planning/teb/teb_planner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "nav/planning/teb/feasibility.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"
#include "nav/planning/teb/teb_optimizer.hpp"
#include "nav/planning/teb/term_via_point.hpp"

namespace bipednav::planning {

namespace {

std::vector<Eigen::Vector2d> Positions(const Band& band) {
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k < band.NumPoses(); ++k) p.push_back(band.Position(k));
  return p;
}

bool Finite(const Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

bool InputsFinite(const TebInputs& in) {
  if (!Finite(in.start) || !Finite(in.goal)) return false;
  if (!std::isfinite(in.start_velocity.vx) || !std::isfinite(in.start_velocity.vy) ||
      !std::isfinite(in.start_velocity.wz)) {
    return false;
  }
  for (const Eigen::Vector2d& p : in.global_path) {
    if (!p.allFinite()) return false;
  }
  for (const TebObstacle& o : in.obstacles) {
    if (!o.position.allFinite() || !o.velocity.allFinite() || !std::isfinite(o.radius)) return false;
  }
  return true;
}

Twist2D CommandFromBand(const Band& band, const TebConfig& c) {
  const SegmentVelocity s = ComputeSegmentVelocity(band, 0, DriveModeOf(c), c.sigmoid_gain);
  Twist2D cmd;
  cmd.vx = std::clamp(s.vx, -c.max_vel_x_backwards, c.max_vel_x);
  cmd.vy = DriveModeOf(c) == DriveMode::kOmnidirectional ? std::clamp(s.vy, -c.max_vel_y, c.max_vel_y) : 0.0;
  cmd.wz = std::clamp(s.w, -c.max_vel_theta, c.max_vel_theta);
  return cmd;
}

// The shortest candidate whose clearance reaches min_dist, else the one with the most clearance.
std::size_t PickClearCandidate(const std::vector<std::vector<Eigen::Vector2d>>& cands,
                               const ObstacleList& obstacles, double min_dist) {
  std::size_t pick = 0;
  double best_clear = -1e300, best_len = 1e300;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    double len = 0.0;
    for (std::size_t j = 1; j < cands[i].size(); ++j) len += (cands[i][j] - cands[i][j - 1]).norm();
    const double cl = std::min(PolylineClearance(cands[i], obstacles), min_dist);
    if (cl > best_clear || (cl == best_clear && len < best_len)) {
      best_clear = cl;
      best_len = len;
      pick = i;
    }
  }
  return pick;
}

}  // namespace

std::vector<Eigen::Vector2d> LookaheadPath(const std::vector<Eigen::Vector2d>& global_path,
                                       const Pose2D& start, const Pose2D& goal, double lookahead,
                                       bool* is_final) {
  std::vector<Eigen::Vector2d> path = global_path;
  if (path.empty()) path.push_back({goal.x, goal.y});
  const Eigen::Vector2d s(start.x, start.y);
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d = (path[i] - s).squaredNorm();
    if (d < best) { best = d; nearest = i; }
  }
  std::vector<Eigen::Vector2d> out{s};
  double length = 0.0;
  bool final_reached = true;
  for (std::size_t i = nearest; i < path.size(); ++i) {
    const double seg = (path[i] - out.back()).norm();
    if (seg < 1e-9) continue;
    if (length + seg > lookahead) {
      out.push_back(out.back() + (path[i] - out.back()) * ((lookahead - length) / seg));
      final_reached = false;
      break;
    }
    length += seg;
    out.push_back(path[i]);
  }
  if (final_reached) {
    const Eigen::Vector2d g(goal.x, goal.y);
    if ((out.back() - g).norm() >= 0.5) {
      final_reached = false;  // the path does not end at the goal: treat its end as a local goal
    } else if (out.size() > 1) {
      out.back() = g;
    } else {
      out.push_back(g);
    }
  }
  if (out.size() < 2) out.push_back(out.back());
  if (is_final) *is_final = final_reached;
  return out;
}

std::vector<Eigen::Vector2d> ClearLookaheadPath(const TebInputs& in, const TebConfig& c, bool* is_final) {
  const double lookahead = c.max_global_plan_lookahead_dist;
  std::vector<Eigen::Vector2d> local = LookaheadPath(in.global_path, in.start, in.goal, lookahead, is_final);
  const double need = c.min_obstacle_dist + c.penalty_epsilon;
  auto clear = [&](const Eigen::Vector2d& p) { return PointClearance(p, 0.0, in.obstacles) >= need; };
  if (*is_final || clear(local.back())) return local;
  // The local goal lies in or next to an obstacle: move it along the path past the obstacle
  // (so the band goes around it), or else back to before it.
  constexpr double kStep = 0.1;
  for (double extra = kStep; extra <= lookahead + 1e-9; extra += kStep) {
    bool fin = false;
    std::vector<Eigen::Vector2d> longer = LookaheadPath(in.global_path, in.start, in.goal, lookahead + extra, &fin);
    if (fin || clear(longer.back())) {
      *is_final = fin;
      return longer;
    }
  }
  for (double shorter = lookahead - kStep; shorter > kStep; shorter -= kStep) {
    bool fin = false;
    std::vector<Eigen::Vector2d> cut = LookaheadPath(in.global_path, in.start, in.goal, shorter, &fin);
    if (clear(cut.back())) {
      *is_final = fin;
      return cut;
    }
  }
  return local;
}

Result<TebPlanner> TebPlanner::Create(const TebConfig& config) {
  if (Result<void> valid = Validate(config); !valid) return MakeError("TebConfig: " + valid.error());
  return TebPlanner(config);
}

void TebPlanner::Reset() {
  bands_.clear();
  selected_id_ = -1;
}

void TebPlanner::AddBand(Band band, const std::vector<ObstacleCluster>& clusters) {
  Tracked t;
  t.signature = WindingSignature(Positions(band), clusters);
  t.band = std::move(band);
  t.id = next_id_++;
  bands_.push_back(std::move(t));
}

TebPlan TebPlanner::Plan(const TebInputs& in) {
  const TebConfig& c = config_;
  TebPlan plan;
  if (!InputsFinite(in)) return plan;
  if (Distance(in.start, in.goal) < c.xy_goal_tolerance &&
      std::abs(AngleDiff(in.start.yaw, in.goal.yaw)) < c.yaw_goal_tolerance) {
    plan.status = TebStatus::kGoalReached;
    Reset();
    return plan;
  }
  bool is_final = true;
  const std::vector<Eigen::Vector2d> local = ClearLookaheadPath(in, c, &is_final);
  const Eigen::Vector2d tail = local.back() - local[local.size() - 2];
  const double goal_yaw = is_final ? in.goal.yaw
                                   : (tail.norm() > 1e-9 ? std::atan2(tail.y(), tail.x()) : in.start.yaw);
  const Pose2D local_goal{local.back().x(), local.back().y(), goal_yaw};
  const std::vector<Eigen::Vector2d> via = SampleViaPoints(local, c.global_plan_viapoint_sep);
  const std::vector<ObstacleCluster> clusters = ClusterObstacles(in.obstacles, c.obstacle_cluster_dist);
  const ProblemInputs pin{in.start_velocity, is_final, &in.obstacles, &via};

  // Warm start: keep the bands whose goal did not jump, with their ends moved; one per class.
  std::vector<Tracked> kept;
  for (Tracked& t : bands_) {
    if (!UpdateBandEnds(t.band, in.start, local_goal, c)) continue;
    t.signature = WindingSignature(Positions(t.band), clusters);
    bool dup = false;
    for (const Tracked& k : kept) dup = dup || SameHomotopyClass(k.signature, t.signature);
    if (!dup) kept.push_back(std::move(t));
  }
  bands_ = std::move(kept);
  const int max_classes = c.enable_homotopy_class_planning ? c.max_number_classes : 1;
  if (static_cast<int>(bands_.size()) > max_classes) bands_.resize(static_cast<std::size_t>(max_classes));
  if (c.enable_homotopy_class_planning) {
    for (const auto& cand : CandidatePaths(local, in.obstacles, clusters, c)) {
      if (static_cast<int>(bands_.size()) >= max_classes) break;
      const HomotopySignature sig = WindingSignature(cand, clusters);
      bool dup = false;
      for (const Tracked& t : bands_) dup = dup || SameHomotopyClass(t.signature, sig);
      if (!dup) AddBand(InitBandAlongPath(cand, in.start.yaw, goal_yaw, c), clusters);
    }
  } else if (bands_.empty()) {
    // One class: start from the shortest candidate clear of the static obstacles.
    const auto cands = CandidatePaths(local, in.obstacles, clusters, c);
    const std::size_t pick = PickClearCandidate(cands, in.obstacles, c.min_obstacle_dist);
    AddBand(InitBandAlongPath(cands[pick], in.start.yaw, goal_yaw, c), clusters);
  }

  // Optimise side by side (each band on its own, on the pool: the selected band, with the larger
  // budget, first), re-classify (a band may slide into another class) and check.
  std::vector<int> evaluations(bands_.size(), 0);
  std::vector<std::function<void()>> tasks;
  for (std::size_t i = 0; i < bands_.size(); ++i) {
    auto task = [this, i, &c, &pin, &in, &clusters, &evaluations] {
      Tracked& t = bands_[i];
      TebConfig budget = c;
      if (t.id != selected_id_ && c.no_outer_iterations_alternatives > 0) {
        budget.no_outer_iterations = std::min(c.no_outer_iterations, c.no_outer_iterations_alternatives);
      }
      if (t.id != selected_id_ && c.no_inner_iterations_alternatives > 0) {
        budget.no_inner_iterations = std::min(c.no_inner_iterations, c.no_inner_iterations_alternatives);
      }
      const OptimizeStats st = OptimizeBand(t.band, pin, budget);
      evaluations[i] = st.evaluations;
      t.cost = st.cost;
      t.signature = WindingSignature(Positions(t.band), clusters);
      t.feasible = BandCollisionFree(t.band, in.obstacles, c.footprint_radius, c.dynamic_feasibility_horizon) &&
                   (in.local_costmap == nullptr ||
                    FirstCostmapCollision(*in.local_costmap, t.band, c.feasibility_check_no_poses,
                                          c.footprint_radius) < 0);
      t.infeasible_cycles = t.feasible ? 0 : t.infeasible_cycles + 1;
    };
    if (bands_[i].id == selected_id_) {
      tasks.insert(tasks.begin(), task);
    } else {
      tasks.push_back(task);
    }
  }
  pool_->RunTasks(tasks);
  std::vector<Tracked> done;
  for (std::size_t i = 0; i < bands_.size(); ++i) {
    Tracked& t = bands_[i];
    plan.evaluations += evaluations[i];
    auto same = std::find_if(done.begin(), done.end(), [&](const Tracked& d) {
      return SameHomotopyClass(d.signature, t.signature);
    });
    if (same == done.end()) {
      done.push_back(std::move(t));
    } else if (t.id == selected_id_ || (same->id != selected_id_ &&
                                        (t.feasible > same->feasible ||
                                         (t.feasible == same->feasible && t.cost < same->cost)))) {
      *same = std::move(t);
    }
  }
  bands_ = std::move(done);
  for (const Tracked& t : bands_) {
    plan.alternatives.push_back({t.band.TimedPoses(), t.cost, t.feasible, t.signature});
  }

  // Select the cheapest feasible band, keeping the current class unless clearly beaten.
  int best = -1, current = -1;
  for (int i = 0; i < static_cast<int>(bands_.size()); ++i) {
    if (!bands_[i].feasible) continue;
    if (best < 0 || bands_[i].cost < bands_[best].cost) best = i;
    if (bands_[i].id == selected_id_) current = i;
  }
  int chosen = best;
  if (current >= 0 && best >= 0 && !(bands_[best].cost < c.selection_cost_hysteresis * bands_[current].cost)) {
    chosen = current;
  }
  if (chosen >= 0) {
    selected_id_ = bands_[chosen].id;
    plan.selected = chosen;
    plan.status = TebStatus::kOk;
    plan.command = CommandFromBand(bands_[chosen].band, c);
  } else {
    selected_id_ = -1;
    plan.status = TebStatus::kNoFeasibleTrajectory;
  }
  // Forget bands stuck in collision (never the chosen one: it is feasible).
  bands_.erase(std::remove_if(bands_.begin(), bands_.end(),
                              [](const Tracked& t) { return t.infeasible_cycles >= kMaxInfeasibleCycles; }),
               bands_.end());
  return plan;
}

}  // namespace bipednav::planning
