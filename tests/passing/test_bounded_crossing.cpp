// Crossing a pacer's wall-to-wall track (bounded_crossing.hpp), against analytic geometry and
// independent brute-force references: the track found on a corridor grid, the to-and-fro
// prediction against a stepped reflection, the go check's gap against the closed-form run, and a
// point robot that follows the plan cycle by cycle past a scripted pacer without ever touching it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/common/cost_values.hpp"
#include "nav/planning/passing/bounded_crossing.hpp"

namespace bipednav::planning {
namespace {

constexpr double kResolution = 0.05;

// A corridor along +x between walls at y = 0 and y = width, marked as the costmap marks walls:
// lethal cells beyond them, the face row with every other cell missing (a wall seen at a slant),
// and inscribed cells within 0.3 m (the footprint) of the face; the grid reaches `margin` m
// beyond each wall; without the top wall when `top_wall` is false.
constexpr double kInflation = 0.3;
CostGrid Corridor(double width, bool top_wall = true, double margin = 0.5) {
  GridGeometry g;
  g.resolution = kResolution;
  g.origin_x = -1.0;
  g.origin_y = -margin;
  g.width = static_cast<int>(std::lround(12.0 / kResolution));
  g.height = static_cast<int>(std::lround((width + 2.0 * margin) / kResolution));
  CostGrid grid(g, cost::kFree);
  for (int j = 0; j < g.height; ++j) {
    const double y = g.CellCenterY(j);
    const bool below = y < 0.0, above = top_wall && y > width;
    const bool face = (below && y > -kResolution) || (above && y < width + kResolution);
    const bool inscribed = y < kInflation || (top_wall && y > width - kInflation);
    for (int i = 0; i < g.width; ++i) {
      if ((below || above) && !(face && i % 2 == 0)) grid.At(Cell{i, j}) = cost::kLethal;
      else if (inscribed) grid.At(Cell{i, j}) = cost::kInscribed;
    }
  }
  return grid;
}

Mover Person(double x, double y, double vx, double vy, int id = 1, double radius = 0.25) {
  return Mover{id, Eigen::Vector2d(x, y), Eigen::Vector2d(vx, vy), radius, radius};
}

BoundedCrossing Crossing(BoundedCrossingConfig c = {}) { return BoundedCrossing::Create(c).value(); }

// A track from a to b (its walls where it ends).
BoundedTrack Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return BoundedTrack{a, b, a, b}; }

TEST(BoundedCrossing, FindsTheTrackBetweenTheWallsOfACorridor) {
  const CostGrid grid = Corridor(2.4);
  const auto track = FindBoundedTrack(grid, Person(5.0, 1.2, 0.0, 0.6), 0.15, 4.5, kInflation);
  ASSERT_TRUE(track.has_value());
  // The walls' lethal cells start at y = 2.4 (above) and end at y = 0 (below), the face row
  // with gaps (x = 5.0 lies in a gap: cell 120 of an origin at −1 m): the face is found on the
  // neighbouring lines, each hit within a cell of the wall.
  EXPECT_NEAR(track->wall_b.y(), 2.4, kResolution + 1e-9);
  EXPECT_NEAR(track->wall_a.y(), 0.0, kResolution + 1e-9);
  EXPECT_NEAR(track->b.y(), track->wall_b.y() - 0.25 - 0.5 * kResolution, 1e-9);
  EXPECT_NEAR(track->a.y(), track->wall_a.y() + 0.25 + 0.5 * kResolution, 1e-9);
  EXPECT_NEAR(track->a.x(), 5.0, 1e-12);
  EXPECT_NEAR(track->b.x(), 5.0, 1e-12);
}

TEST(BoundedCrossing, FindsTheWallWithinThePacersOwnInflation) {
  // 0.4 m from the top wall and walking towards it, the pacer has the wall's marks within its
  // own inflated radius (0.25 + 0.3 m): the track still ends at that wall, not beyond it.
  const CostGrid grid = Corridor(2.4);
  for (const double vy : {0.6, -0.6}) {
    const auto track = FindBoundedTrack(grid, Person(5.0, 2.0, 0.0, vy), 0.15, 4.5, kInflation);
    ASSERT_TRUE(track.has_value());
    const Eigen::Vector2d top = vy > 0.0 ? track->wall_b : track->wall_a;
    const Eigen::Vector2d bottom = vy > 0.0 ? track->wall_a : track->wall_b;
    EXPECT_NEAR(top.y(), 2.4, 2.0 * kResolution);
    EXPECT_NEAR(bottom.y(), 0.0, 2.0 * kResolution);
  }
}

// `grid` with every lethal cell in the box |x - x0| < half_gap, y > y_from removed (what the
// sensors did not see of a wall), and the inscribed cells recomputed by brute force: every
// non-lethal cell whose centre lies within kInflation of a lethal cell's centre.
CostGrid WithHiddenWall(CostGrid grid, double x0, double half_gap, double y_from) {
  const GridGeometry& g = grid.geometry;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const double x = g.CellCenterX(i), y = g.CellCenterY(j);
      if (std::abs(x - x0) < half_gap && y > y_from && grid.At(Cell{i, j}) == cost::kLethal) grid.At(Cell{i, j}) = cost::kFree;
      if (grid.At(Cell{i, j}) == cost::kInscribed) grid.At(Cell{i, j}) = cost::kFree;
    }
  const CostGrid marks = grid;
  const int reach = static_cast<int>(std::ceil(kInflation / kResolution));
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (marks.At(Cell{i, j}) == cost::kLethal) continue;
      for (int dj = -reach; dj <= reach; ++dj)
        for (int di = -reach; di <= reach; ++di) {
          const Cell c{i + di, j + dj};
          if (!g.Contains(c) || marks.At(c) != cost::kLethal) continue;
          if (std::hypot(di * kResolution, dj * kResolution) <= kInflation) grid.At(Cell{i, j}) = cost::kInscribed;
        }
    }
  return grid;
}

TEST(BoundedCrossing, FindsAWallWhoseFaceBehindThePacerWasNotSeen) {
  // The top wall's marks missing for 0.4 m where the pacer's line meets it (the pacer hid it):
  // the line turns inscribed 0.22 m short of the wall (the marks either side are 0.2 m off it);
  // the wall's face is the nearest of those marks along the line, at y = 2.4, not 0.3 m beyond
  // where the line turned inscribed.
  const CostGrid grid = WithHiddenWall(Corridor(2.4), 5.0, 0.2, 2.4);
  ASSERT_NE(grid.At(*grid.geometry.WorldToCell(5.0, 2.42)), cost::kLethal);
  const auto track = FindBoundedTrack(grid, Person(5.0, 1.2, 0.0, 0.6), 0.15, 4.5, kInflation);
  ASSERT_TRUE(track.has_value());
  EXPECT_NEAR(track->wall_b.y(), 2.4, kResolution + 1e-9);
  EXPECT_NEAR(track->wall_a.y(), 0.0, kResolution + 1e-9);
}

TEST(BoundedCrossing, NoTrackWhenTheLineIsOpenTooLongOrTheMoverSlow) {
  EXPECT_FALSE(FindBoundedTrack(Corridor(2.4, /*top_wall=*/false), Person(5.0, 1.2, 0.0, 0.6), 0.15, 4.5, kInflation));
  EXPECT_FALSE(FindBoundedTrack(Corridor(2.4), Person(5.0, 1.2, 0.0, 0.6), 0.15, 2.0, kInflation));  // 2.4 m wall to wall
  EXPECT_FALSE(FindBoundedTrack(Corridor(2.4), Person(5.0, 1.2, 0.0, 0.1), 0.15, 4.5, kInflation));
  // Along the corridor the line leaves the grid: not a crossing.
  EXPECT_FALSE(FindBoundedTrack(Corridor(2.4), Person(5.0, 1.2, 0.6, 0.0), 0.15, 4.5, kInflation));
}

TEST(BoundedCrossing, ToAndFroMatchesASteppedReflection) {
  const BoundedTrack track = Segment(Eigen::Vector2d(2.0, 0.5), Eigen::Vector2d(2.0, 2.5));
  const double speed = 0.6;
  for (const bool towards_b : {true, false}) {
    // Brute force: step a point at 1e-4 s, reversing at the ends.
    double y = 1.1, v = towards_b ? speed : -speed, t = 0.0;
    for (const double check : {0.5, 1.7, 3.3, 6.0, 9.9}) {
      while (t < check - 1e-9) {
        y += v * 1e-4;
        if (y > 2.5) { y = 5.0 - y; v = -v; }
        if (y < 0.5) { y = 1.0 - y; v = -v; }
        t += 1e-4;
      }
      const Eigen::Vector2d p = PingPong(track, Eigen::Vector2d(2.0, 1.1), towards_b, speed, check);
      EXPECT_NEAR(p.y(), y, 1e-3) << "t " << check << " towards_b " << towards_b;
      EXPECT_NEAR(p.x(), 2.0, 1e-12);
    }
  }
}

TEST(BoundedCrossing, TurnFromExcursionIsTheMidpointOfTheWalkThere) {
  // Out through s = 1.0 at t = 2 s, back through s = 1.2 at t = 5 s at 0.6 m/s: 1.8 m walked,
  // turning at (1.0 + 1.2 + 1.8) / 2 = 2.0 (towards the positive end) or 0.2 (towards the start).
  EXPECT_NEAR(TurnFromExcursion(1.0, 2.0, 1.2, 5.0, 0.6, true), 2.0, 1e-12);
  EXPECT_NEAR(TurnFromExcursion(1.0, 2.0, 1.2, 5.0, 0.6, false), 0.2, 1e-12);
}

TEST(BoundedCrossing, TimesThePacersTurnsWhereTheTrackerLosesItByTheWalls) {
  // A pacer on x = 5 between y = 0.4 and 2.0 at 0.6 m/s in a 2.4 m corridor, unseen within
  // 0.5 m of either wall (its cells join the wall's); the robot stands far back.
  const CostGrid grid = Corridor(2.4);
  BoundedCrossing crossing = Crossing();
  const BoundedCrossingConfig c;
  const std::vector<Eigen::Vector2d> route{Eigen::Vector2d(1.0, 1.2), Eigen::Vector2d(9.0, 1.2)};
  BoundedCrossingPlan plan;
  bool checked_fallback = false;
  for (double t = 1.0; t < 16.0; t += 0.1) {  // from y = 1.0, walking up
    const double phase = std::fmod(0.6 * t, 3.2);
    const double y = phase <= 1.6 ? 0.4 + phase : 2.0 - (phase - 1.6);
    const bool up = phase <= 1.6;
    std::vector<Mover> seen;
    if (y > 0.5 && y < 1.9) seen.push_back(Person(5.0, y, 0.0, up ? 0.6 : -0.6));
    plan = crossing.Plan(route, 0.0, 0.0, seen, grid, t);
    ASSERT_TRUE(plan.active) << "t " << t;
    if (!checked_fallback) {
      // Before any turn was timed: at the lane's end the track's own end (the pacer leaves it
      // late), at the far end turn_margin short of it (it comes back early).
      checked_fallback = true;
      const Eigen::Vector2d hold = plan.route.back();  // holding: the hold point, by the lane's end
      const bool lane_at_a = std::abs(hold.y() - plan.track.a.y()) < std::abs(hold.y() - plan.track.b.y());
      const Eigen::Vector2d lane_end = lane_at_a ? plan.track.a : plan.track.b;
      const Eigen::Vector2d far_end = lane_at_a ? plan.track.b : plan.track.a;
      const Eigen::Vector2d lane_turn = lane_at_a ? plan.turn_a : plan.turn_b;
      const Eigen::Vector2d far_turn = lane_at_a ? plan.turn_b : plan.turn_a;
      EXPECT_NEAR((lane_turn - lane_end).norm(), 0.0, 1e-9);
      EXPECT_NEAR((far_turn - far_end).norm(), c.turn_margin, 1e-9);
    }
  }
  // Timed from the crossings of the midpoint: within a few centimetres of the real turns (the
  // crossings are interpolated between sightings 0.1 s apart).
  const double low = std::min(plan.turn_a.y(), plan.turn_b.y()), high = std::max(plan.turn_a.y(), plan.turn_b.y());
  EXPECT_NEAR(low, 0.4, 0.03);
  EXPECT_NEAR(high, 2.0, 0.03);
}

TEST(BoundedCrossing, GoCheckGapMatchesTheClosedFormRun) {
  // A standing "pacer" 2 m beside a straight run: the smallest gap is where the robot passes it.
  RobotRun run;
  run.path = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(10.0, 0.0)};
  run.s_exit = 5.0;
  run.accel = 0.3;
  run.max_speed = 0.5;
  run.radius = 0.3;
  PacerPrediction still;
  still.track = Segment(Eigen::Vector2d(2.5, 2.0), Eigen::Vector2d(2.5, 2.0));
  still.position = still.track.a;
  still.radius = 0.25;
  const RunThrough r = CheckRunThrough(run, still, {}, 0.01, 30.0);
  EXPECT_TRUE(r.through);
  EXPECT_NEAR(r.min_gap, 2.0 - 0.55, 1e-3);
  // Not through within a horizon shorter than the run: from rest, 5 m at 0.3 m/s² and 0.5 m/s
  // take 0.5/0.3 + (5 − 0.5²/0.6)/0.5 = 10.83 s.
  EXPECT_FALSE(CheckRunThrough(run, still, {}, 0.01, 10.7).through);
  EXPECT_TRUE(CheckRunThrough(run, still, {}, 0.01, 10.95).through);
  // A pacer crossing the run at x = 2.5: the gap against an independent evaluation of both
  // motions in closed form at every 1 ms.
  PacerPrediction pacer;
  pacer.track = Segment(Eigen::Vector2d(2.5, -1.5), Eigen::Vector2d(2.5, 1.5));
  pacer.position = Eigen::Vector2d(2.5, -1.5);
  pacer.towards_b = true;
  pacer.speed = 0.4;
  pacer.radius = 0.25;
  run.start_delay = 1.0;
  const RunThrough crossing = CheckRunThrough(run, pacer, {}, 0.001, 30.0);
  double brute = INFINITY;
  for (double t = 0.0; t <= 30.0; t += 0.001) {
    const double moving = std::max(0.0, t - 1.0);
    const double s = moving < 0.5 / 0.3 ? 0.15 * moving * moving : 0.5 * 0.5 / 0.6 + 0.5 * (moving - 0.5 / 0.3);
    double phase = std::fmod(0.4 * t, 6.0);
    const double y = phase <= 3.0 ? -1.5 + phase : 1.5 - (phase - 3.0);
    brute = std::min(brute, std::hypot(s - 2.5, y) - 0.55);
    if (s >= 5.0) break;
  }
  EXPECT_NEAR(crossing.min_gap, brute, 5e-3);
  // Someone else walking towards the robot 0.4 m beside its run, straight on at 0.5 m/s: the
  // gap counts them too, against the same closed-form run.
  const Mover walker{2, Eigen::Vector2d(9.0, 0.4), Eigen::Vector2d(-0.5, 0.0), 0.25, 0.25};
  const RunThrough both = CheckRunThrough(run, still, {walker}, 0.001, 30.0);
  double brute_walker = INFINITY;
  for (double t = 0.0; t <= 30.0; t += 0.001) {
    const double moving = std::max(0.0, t - 1.0);
    const double s = moving < 0.5 / 0.3 ? 0.15 * moving * moving : 0.5 * 0.5 / 0.6 + 0.5 * (moving - 0.5 / 0.3);
    brute_walker = std::min(brute_walker, std::hypot(s - (9.0 - 0.5 * t), 0.4) - 0.55);
    if (s >= 5.0) break;
  }
  EXPECT_LT(brute_walker, 2.0 - 0.55);  // the walker, not the standing pacer, sets the gap
  EXPECT_NEAR(both.min_gap, brute_walker, 5e-3);
}

TEST(BoundedCrossing, DoesNotGoWhenSomeoneElseIsAboutToCrossTheLane) {
  // A 3.6 m corridor where the robot, standing at the hold point, would go at once, and a walker
  // coming down the corridor along the lane towards the robot: it holds instead.
  const CostGrid grid = Corridor(3.6);
  const Mover pacer = Person(5.0, 1.0, 0.0, 0.4, 1);
  // From the corridor's middle, off the lane, the robot first walks to the hold point.
  BoundedCrossing probe = Crossing();
  const BoundedCrossingPlan off_lane =
      probe.Plan({Eigen::Vector2d(2.0, 1.8), Eigen::Vector2d(9.0, 1.8)}, 0.0, 0.5, {pacer}, grid, 0.0);
  ASSERT_TRUE(off_lane.active);
  EXPECT_FALSE(off_lane.go);
  // The lane lies along the wall the pacer walks away from (y = 0): the walker comes along it.
  const Eigen::Vector2d hold = off_lane.route.back();
  EXPECT_LT(hold.y(), 1.0);
  const std::vector<Eigen::Vector2d> route{hold, Eigen::Vector2d(9.0, 1.8)};
  BoundedCrossing alone = Crossing();
  const BoundedCrossingPlan free_lane = alone.Plan(route, 0.0, 0.0, {pacer}, grid, 0.0);
  ASSERT_TRUE(free_lane.active);
  ASSERT_TRUE(free_lane.go);
  BoundedCrossing crowded = Crossing();
  const Mover walker = Person(8.0, hold.y(), -0.5, 0.0, 2);
  const BoundedCrossingPlan blocked = crowded.Plan(route, 0.0, 0.0, {pacer, walker}, grid, 0.0);
  ASSERT_TRUE(blocked.active);
  EXPECT_FALSE(blocked.go);
  EXPECT_LT(blocked.min_gap, free_lane.min_gap);
}

// A point robot that does what each cycle's plan says (walk its route at up to 0.5 m/s, or the
// plan's speed limit while going, accelerating and braking at 0.3 m/s², stop at its end) along a corridor with a scripted pacer
// on x = 5; returns the smallest centre distance and whether it got past x = 6.
struct Outcome {
  double min_distance = INFINITY;
  bool passed = false;
  int holds = 0;
};
Outcome FollowPlans(double width, double pacer_speed, double seconds) {
  const CostGrid grid = Corridor(width);
  BoundedCrossing crossing = Crossing();
  const double low = 0.4, high = width - 0.4, span = high - low;
  Eigen::Vector2d robot(1.0, width / 2.0);
  double v = 0.0;
  Outcome out;
  for (double t = 0.0; t < seconds; t += 0.1) {
    double phase = std::fmod(pacer_speed * t, 2.0 * span);
    const double py = phase <= span ? low + phase : high - (phase - span);
    const double vy = phase <= span ? pacer_speed : -pacer_speed;
    const Eigen::Vector2d pacer(5.0, py);
    out.min_distance = std::min(out.min_distance, (robot - pacer).norm());
    if (robot.x() > 6.0) {
      out.passed = true;
      break;
    }
    const std::vector<Eigen::Vector2d> route{robot, Eigen::Vector2d(9.0, width / 2.0)};
    const BoundedCrossingPlan plan = crossing.Plan(route, 0.0, v, {Person(5.0, py, 0.0, vy)}, grid, t);
    const std::vector<Eigen::Vector2d>& path = plan.active ? plan.route : route;
    out.holds += plan.active && !plan.go ? 1 : 0;
    // Holding at the hold point the robot stands, as TebLocalPlanner makes it; otherwise (past
    // it, the route leads back to it) it walks 0.1 s along the path, braking to stop at its end.
    if (plan.active && !plan.go && plan.wait_s < 0.1) {
      v = 0.0;
      continue;
    }
    double left = 0.0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) left += (path[k + 1] - path[k]).norm();
    v = std::min({plan.active && plan.go ? plan.speed_limit : 0.5, v + 0.3 * 0.1, std::sqrt(2.0 * 0.3 * left)});
    double step = std::min(v * 0.1, left);
    for (std::size_t k = 0; k + 1 < path.size() && step > 1e-12; ++k) {
      const double seg = (path[k + 1] - path[k]).norm();
      if (seg < 1e-12) continue;
      const double move = std::min(step, seg);
      robot += move * (path[k + 1] - path[k]) / seg;
      step -= move;
      if (move < seg) break;
    }
  }
  return out;
}

TEST(BoundedCrossing, APointRobotFollowingThePlanPassesAPacerWithoutContact) {
  // 3.0 m corridor, 0.5 m/s pacer: a window exists; the robot waits, then crosses.
  const Outcome wide = FollowPlans(3.0, 0.5, 60.0);
  EXPECT_TRUE(wide.passed);
  EXPECT_GT(wide.holds, 0);
  EXPECT_GT(wide.min_distance, 0.55);
}

TEST(BoundedCrossing, APointRobotCrossesBehindAPacerInTheIssuesCorridor) {
  // The corridor issue 17 was filed for: 2.4 m, a pacer at 0.6 m/s. The window is short (the
  // pacer is out of the lane's reach for about 2 s of every 5.3 s): the robot holds, then walks
  // the go check's run and passes behind it.
  const Outcome narrow = FollowPlans(2.4, 0.6, 60.0);
  EXPECT_TRUE(narrow.passed);
  EXPECT_GT(narrow.holds, 0);
  // Centre distance above the two radii (0.55 m) by at least the gap a go may shrink to.
  const BoundedCrossingConfig c;
  EXPECT_GT(narrow.min_distance, 0.55 + c.go_gap - c.hysteresis_gap);
}

TEST(BoundedCrossing, FromTheHoldPointAGoWaitsForAClearlyWiderGap) {
  // The robot standing at the hold point of a 3.0 m corridor, a pacer walking to and fro between
  // y = 0.4 and 2.6 at 0.5 m/s, first seen coming down towards the lane's wall: once it has
  // turned there and walks away, the first go keeps go_gap, but a go a moment later keeps
  // better_gap more, so the robot waits for it (without the rule, better_within 0, it goes at
  // the first); it goes later and with a wider gap.
  const CostGrid grid = Corridor(3.0);
  const auto pacer_at = [](double t) {
    const double phase = std::fmod(0.5 * t, 4.4);
    return phase <= 2.2 ? Person(5.0, 0.4 + phase, 0.0, 0.5) : Person(5.0, 2.6 - (phase - 2.2), 0.0, -0.5);
  };
  const double t0 = 7.6;  // y = 1.0, walking down
  BoundedCrossing probe = Crossing();
  const Eigen::Vector2d hold =
      probe.Plan({Eigen::Vector2d(2.0, 1.5), Eigen::Vector2d(9.0, 1.5)}, 0.0, 0.5, {pacer_at(t0)}, grid, t0).route.back();
  const std::vector<Eigen::Vector2d> route{hold, Eigen::Vector2d(9.0, 1.5)};
  const auto first_go = [&](BoundedCrossing crossing, double* gap) {
    for (double t = t0; t < 30.0; t += 0.1) {
      const BoundedCrossingPlan plan = crossing.Plan(route, 0.0, 0.0, {pacer_at(t)}, grid, t);
      if (plan.go) {
        *gap = plan.min_gap;
        return t;
      }
    }
    return std::numeric_limits<double>::infinity();
  };
  BoundedCrossingConfig eager_config;
  eager_config.better_within = 0.0;
  double eager_gap = 0.0, patient_gap = 0.0;
  const double eager = first_go(Crossing(eager_config), &eager_gap);
  const double patient = first_go(Crossing(), &patient_gap);
  ASSERT_LT(eager, 30.0);
  ASSERT_LT(patient, 30.0);
  EXPECT_GE(eager_gap, BoundedCrossingConfig{}.go_gap);
  EXPECT_GT(patient, eager);
  EXPECT_GT(patient_gap, eager_gap);
}

TEST(BoundedCrossing, WithoutAWindowTheRobotWaitsOutOfReach) {
  // 1.8 m corridor: the pacer is always within reach of any lane; the robot never goes.
  const Outcome narrow = FollowPlans(1.8, 0.6, 60.0);
  EXPECT_FALSE(narrow.passed);
  EXPECT_GT(narrow.min_distance, 0.55);
}

TEST(BoundedCrossing, KeepsTheLaneWhenTheTrackerRenamesThePacer) {
  const CostGrid grid = Corridor(3.0);
  BoundedCrossing crossing = Crossing();
  const std::vector<Eigen::Vector2d> route{Eigen::Vector2d(2.0, 1.5), Eigen::Vector2d(9.0, 1.5)};
  // Walking up: the lane is at the end it walks away from (the bottom: the robot passes behind
  // it), clear of the wall by the footprint and wall_clearance.
  const BoundedCrossingPlan up = crossing.Plan(route, 0.0, 0.0, {Person(5.0, 1.5, 0.0, 0.5, 7)}, grid, 0.0);
  ASSERT_TRUE(up.active);
  EXPECT_LT(up.lateral, 0.0);
  const BoundedCrossingConfig c;
  EXPECT_NEAR(1.5 + up.lateral, c.robot_radius + c.wall_clearance, kResolution + 1e-9);
  // Lost for 2 s, then seen walking down under a new id: the same track, the same lane.
  const BoundedCrossingPlan down = crossing.Plan(route, 0.0, 0.0, {Person(5.0, 2.0, 0.0, -0.5, 8)}, grid, 2.0);
  ASSERT_TRUE(down.active);
  EXPECT_EQ(down.mover_id, 8);
  EXPECT_NEAR(down.lateral, up.lateral, 1e-9);
}

TEST(BoundedCrossing, NoTrackWhenItEndsAtSomeoneStandingRatherThanAWall) {
  // An open hall side (no top wall) with a person standing on the walker's line, marked as the
  // costmap marks one: lethal within 0.25 m, inscribed within 0.25 + 0.3 m.
  CostGrid grid = Corridor(3.0, /*top_wall=*/false, /*margin=*/1.5);
  for (int j = 0; j < grid.geometry.height; ++j) {
    for (int i = 0; i < grid.geometry.width; ++i) {
      const double r = std::hypot(grid.geometry.CellCenterX(i) - 5.0, grid.geometry.CellCenterY(j) - 3.0);
      if (r < 0.25) grid.At(Cell{i, j}) = cost::kLethal;
      else if (r < 0.55 && grid.At(Cell{i, j}) == cost::kFree) grid.At(Cell{i, j}) = cost::kInscribed;
    }
  }
  EXPECT_FALSE(FindBoundedTrack(grid, Person(5.0, 1.5, 0.0, 0.5), 0.15, 4.5, kInflation));
  // The same line between two walls is bounded.
  EXPECT_TRUE(FindBoundedTrack(Corridor(3.0), Person(5.0, 1.5, 0.0, 0.5), 0.15, 4.5, kInflation));
}

TEST(BoundedCrossing, ATrackTheRobotIsAlreadyAtIsNotTakenUp) {
  const CostGrid grid = Corridor(3.0);
  BoundedCrossing crossing = Crossing();
  // The robot 0.3 m past the pacer's line (seen again from its far side): inactive.
  const std::vector<Eigen::Vector2d> route{Eigen::Vector2d(5.3, 1.5), Eigen::Vector2d(9.0, 1.5)};
  EXPECT_FALSE(crossing.Plan(route, 0.0, 0.3, {Person(5.0, 2.2, 0.0, 0.5)}, grid, 0.0).active);
  // Behind the robot altogether: inactive too.
  const std::vector<Eigen::Vector2d> on{Eigen::Vector2d(6.5, 1.5), Eigen::Vector2d(9.0, 1.5)};
  EXPECT_FALSE(crossing.Plan(on, 0.0, 0.3, {Person(5.0, 2.2, 0.0, 0.5)}, grid, 0.1).active);
}

TEST(BoundedCrossing, StaysActiveUntilTheRobotIsPastTheLeavePoint) {
  // Taken up with the robot before the track (x = 5), then with the robot beyond it: active
  // while the route comes within the leave distance (footprint + pacer + go gap = 0.8 m) of the
  // track's line, though out of its reach (0.55 m), inactive beyond.
  const CostGrid grid = Corridor(3.0);
  const BoundedCrossingConfig c;
  const double leave = c.robot_radius + 0.25 + c.go_gap;
  BoundedCrossing crossing = Crossing();
  const Mover pacer = Person(5.0, 2.2, 0.0, 0.5);
  ASSERT_TRUE(crossing.Plan({Eigen::Vector2d(2.0, 1.5), Eigen::Vector2d(9.0, 1.5)}, 0.0, 0.0, {pacer}, grid, 0.0).active);
  const auto from = [](double x) { return std::vector<Eigen::Vector2d>{Eigen::Vector2d(x, 0.6), Eigen::Vector2d(9.0, 0.6)}; };
  EXPECT_TRUE(crossing.Plan(from(5.0 + leave - 0.1), 0.0, 0.5, {pacer}, grid, 0.1).active);
  EXPECT_FALSE(crossing.Plan(from(5.0 + leave + 0.1), 0.0, 0.5, {pacer}, grid, 0.2).active);
}

TEST(BoundedCrossing, ValidateNamesTheBadField) {
  BoundedCrossingConfig c;
  c.hysteresis_gap = c.go_gap + 0.1;
  EXPECT_NE(Validate(c).error().find("hysteresis_gap"), std::string::npos);
  c = {};
  c.accel_factor = 0.0;
  EXPECT_NE(Validate(c).error().find("accel_factor"), std::string::npos);
  c = {};
  c.better_step = 0.0;
  EXPECT_NE(Validate(c).error().find("better_step"), std::string::npos);
  EXPECT_TRUE(Validate(BoundedCrossingConfig{}).ok());
}

}  // namespace
}  // namespace bipednav::planning
