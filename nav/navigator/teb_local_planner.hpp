// LocalPlanner (executive interface) on the Timed-Elastic-Band planner over the local costmap:
// obstacles are the local map's lethal cells near the robot (CostGridObstacleExtractor) plus the
// tracked moving obstacles with their velocities (both from the tick's PlanningInputs), the
// local costmap itself serves the feasibility check, and the band follows the global path.
// With time-aware passing (the default) the passing decision (nav/planning/passing/
// passing_decision.hpp) runs first; crossing movers are taken out of the costmap copy TEB plans
// on (mover_mask.hpp: each counts once, predicted along the band), head-on, overtaking and
// standing ones stay in it (its feasibility check keeps the band off where they are), and the
// decision limits the commanded speed: slow down to
// pass behind a crossing pedestrian, or wait at the stand-off. While the robot waits on a mover,
// a band that is infeasible because of it is answered with a zero command (wait), not with a
// failure that would start the executive's recovery (stop, back off, replan): the recovery stays
// for blockages that do not clear by themselves. A head-on mover near the robot's line shifts
// the route TEB follows to one side, kept per mover (head_on_offset.hpp). A mover pacing between
// two walls across the route is handled by the bounded crossing first (bounded_crossing.hpp,
// `bounded_crossing`): its passing decision is void, the route becomes the lane beside the
// pacer's track (through, or ending at the hold point), TEB sees the pacer standing while the
// robot holds and not at all once it goes (the go check cleared the run against its to-and-fro
// walk, which a straight-line prediction cannot represent), the costmap TEB plans on has the
// whole track cleared (mover_mask.hpp ClearTrack: the marks left where the pacer turned by a
// wall would block the lane, their inflation the band's first poses), at the hold point the
// robot stands and turns along the lane instead of running a band, and going, the command is
// no faster than the go check's run (the plan's speed_limit; the turn is kept) and the pacer
// does not limit it below (the go check judges the pacer; stop in time's straight-line
// prediction walks a pacer heading for its turn into the lane). Then the command is limited
// so that the robot can always stop before a tracked mover (stop_in_time.hpp). Last, when a
// walking mover's track reaches the robot where it stands and the command does not get it out
// of the way, an escape command replaces it (evasion.hpp, `evasion`); a band that was infeasible
// is then answered with the escape, not with a failure. Off, the planner
// behaves as before this decision existed (movers also in the costmap, no speed limit).
// Frame: odometry; command: body frame.
#pragma once

#include <memory>

#include "nav/executive/planner_interfaces.hpp"
#include "nav/navigator/mover_mask.hpp"
#include "nav/planning/passing/bounded_crossing.hpp"
#include "nav/planning/passing/evasion.hpp"
#include "nav/planning/passing/head_on_offset.hpp"
#include "nav/planning/passing/passing_decision.hpp"
#include "nav/planning/passing/stop_in_time.hpp"
#include "nav/planning/teb/costgrid_obstacles.hpp"
#include "nav/planning/teb/teb_planner.hpp"

namespace bipednav::nav {

struct TimeAwarePassingConfig {
  bool enabled = true;                 // false: today's purely spatial avoidance
  planning::PassingConfig decision;    // stand-off, time-to-collision threshold, hysteresis …
  MoverMaskConfig mask;
  planning::HeadOnOffsetConfig head_on;  // keeping to one side of head-on movers
  planning::StopInTimeConfig stop;     // closing-speed limit near movers (braking, reaction time, gap)
  bool bounded_crossing = true;        // cross a pacer's wall-to-wall track behind it (bounded_crossing.hpp)
  planning::BoundedCrossingConfig bounded;
  bool evasion = true;                 // step out of a walking mover's way (evasion.hpp)
  planning::EvasionConfig evade;
};

class TebLocalPlanner final : public LocalPlanner {
 public:
  static Result<std::shared_ptr<TebLocalPlanner>> Create(const planning::TebConfig& teb,
                                                         const planning::CostGridObstacleConfig& obstacles,
                                                         const TimeAwarePassingConfig& passing);

  /// Plans on world.local_costmap (no costmap: obstacles from the movers only) with world.movers;
  /// times itself into world.timings (stage "local_planner").
  LocalPlan Compute(const Pose2D& pose, const Twist2D& velocity, const std::vector<Pose2D>& global_path,
                    const Pose2D& goal, const PlanningInputs& world) override;
  void Reset() override {
    teb_.Reset();
    passing_.Reset();
    head_on_.Reset();
    bounded_.Reset();
    last_evasion_ = planning::EvasionResult{};
  }

  const planning::TebPlan& last_plan() const { return last_; }
  /// The passing decision of the last Compute() (empty when time-aware passing is off; a pacer
  /// handled by the bounded crossing has no decision in it).
  const planning::PassingResult& last_passing() const { return last_passing_; }
  /// The head-on shift of the last Compute() (side kNone when nothing was shifted).
  const planning::HeadOnShift& last_head_on() const { return last_head_on_; }
  /// The bounded crossing of the last Compute() (inactive when there was none).
  const planning::BoundedCrossingPlan& last_bounded() const { return last_bounded_; }
  /// The evasion filter's result of the last Compute() (not threatened when there was none).
  const planning::EvasionResult& last_evasion() const { return last_evasion_; }

 private:
  TebLocalPlanner(planning::TebPlanner teb, planning::CostGridObstacleExtractor extractor,
                  planning::PassingDecider passing, planning::HeadOnOffset head_on, planning::StopInTime stop,
                  planning::BoundedCrossing bounded, planning::Evasion evasion, const TimeAwarePassingConfig& config)
      : teb_(std::move(teb)), extractor_(std::move(extractor)), passing_(std::move(passing)),
        head_on_(std::move(head_on)), stop_(stop), bounded_(std::move(bounded)), evasion_(evasion), config_(config) {}
  planning::TebPlanner teb_;
  planning::CostGridObstacleExtractor extractor_;
  planning::PassingDecider passing_;
  planning::HeadOnOffset head_on_;
  planning::StopInTime stop_;
  planning::BoundedCrossing bounded_;
  planning::Evasion evasion_;
  TimeAwarePassingConfig config_;
  CostGrid masked_;  // the costmap without the movers (time-aware passing), reused buffer
  CostGrid walls_;   // the costmap without any mover: where bounded tracks end
  planning::TebPlan last_;
  planning::PassingResult last_passing_;
  planning::HeadOnShift last_head_on_;
  planning::BoundedCrossingPlan last_bounded_;
  planning::EvasionResult last_evasion_;
};

}  // namespace bipednav::nav
