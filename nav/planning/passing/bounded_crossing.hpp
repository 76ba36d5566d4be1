// Crossing the track of a person who walks to and fro between two walls: someone pacing across
// a corridor or a narrow hall. The stand-off rules of passing_decision.hpp, fed straight-line
// predictions, find no lasting window there: the pacer turns at a wall and is back before the
// robot is through, and a robot caught inside the track gets walked into. A person instead
// waits beside the pacer's track near one wall, out of reach, and walks through behind the pacer
// as it leaves that wall, past before it comes back. World (odometry) frame; m, s, rad.
//
// Bounded track: a mover of speed ≥ min_speed whose line through its centre along its velocity
// meets an obstacle of the grid (the costmap without the movers) on both sides, within
// max_track_length wall to wall, marching outwards every half cell from beyond its own inflated
// marks (within them, from just beyond its body, only a wall's lethal cell ends the line: a pacer
// by a wall has that wall's marks inside its own inflation); the line stops at the first lethal or
// inscribed cell (a slanted wall's marks have gaps, its inflation has none) and the obstacle is the
// nearest lethal cell along the line among those within the inscribed radius (r) plus a cell of
// where it stopped (what made that cell inscribed: the wall's face right on the line may not have
// been seen, the pacer hid it), else r beyond it. A line that leaves the grid first is not bounded,
// nor one that ends at something narrower than a wall (no lethal or inscribed cells 0.7 m to both
// sides of the hit, within 0.2 m beyond it: someone standing, a post; people standing side by side
// do pass for a wall). Its centre turns at A and B, the hits W_A, W_B pulled back by its radius
// plus half a cell. A track is taken up when the route, ahead of the robot and not at it, comes
// within reach = r + r_m + wait_gap of segment AB (r_m the mover's body radius); the first such
// along the route. A mover within 0.35 m of the remembered track and moving along it (within
// 0.6 rad, or too slowly to tell) continues it whatever its id (the tracker loses people near
// walls and at their turns). Each end (A with W_A, B with W_B) is the median of the last 40
// found from sightings at least 0.8 m from that wall (nearer, the mover's mask or the mover hides
// the wall's face and the line runs on through the gap; a turn's leftover marks end a line short;
// early on a wall may not have been seen yet). Speed and body radius are the medians of the last
// 40 sightings (the tracker's fitted circle: its covering radius is ~0.1 m more); unseen for
// `memory` s, the track is dropped, and so it is once the route no longer comes within reach of
// it nor within the leave distance pass (below) of it: the robot is past the leave point, where
// the go check's run ends (dropped any sooner, the stand-off rules' wider zone had the robot
// yield beside the track's end, where the pacer came back and walked up to it).
// Lane: E is the track's end the mover walked away from when the track was taken up (the robot
// passes behind it; kept while the robot has not passed, across re-detections within 1 m), u the
// unit vector from the far end towards E, d the direction straight across the track (normal to
// u) the way the route crosses it, L = W_E − (r + wall_clearance) u the lane point, and the lane
// the line through L along d (L's offset from the route, |offset| ≤ max_shift). Along it, from L:
// the wait point at −reach, the hold point run_up before it, the leave point at pass
// (pass = r + r_m + go_gap) and the lane's end `ramp` beyond; the route rejoins 2 ramp beyond the
// leave point. (Not the route's own direction: the route starts at the robot, so from a robot by
// one wall it slants towards the goal and tilts the hold point into that wall's inflation.)
// Prediction: the mover walks to and fro between its turns at speed_margin · its median speed,
// from its last position. Each turn is timed from the mover's last excursion beyond the track's
// midpoint, out through it and back (TurnFromExcursion: the tracker loses a pacer close to a wall,
// where its cells join the wall's), at least its radius from the wall; until one is timed, the
// turn is where it is latest for the robot: at E the track's end (the pacer leaves late), at the
// far end turn_margin short of it (it comes back early).
// Go check (CheckRunThrough): the robot walks the lane from where it is, first turning onto d in
// place at turn_rate if it stands facing more than 0.2 rad away, then accelerating at accel_factor
// · accel_limit to max_speed, sampled every dt until past the leave point; it starts from its
// measured speed while walking up to the hold point, from rest at the hold point (within 0.2 m:
// the local planner commands no motion there and the gait's sway reads as 0.1-0.3 m/s) or past
// it, and, going, from the speed of the go's own run by now (speed_limit holds the robot to that
// run: ahead of it, it would meet the pacer early). Its footprint must keep go_gap (go_gap −
// hysteresis_gap once going) from the predicted mover and from every other tracked mover walking
// straight on (a robot that goes with someone else about to cross the lane would stop inside the
// pacer's track). A go needs the robot on the lane (within 0.3 m of its line: off it, the robot
// first walks to the hold point, as the local planner would cut the corner of a run joining the
// lane further on, towards the track) and, from the hold point, waits while a go up to
// better_within s later (tried every better_step s) would keep better_gap more (the window widens
// as the pacer walks away: passing closer than need be gains nothing). Go: the route is the lane
// (robot, stations ahead, rejoin). Hold: the route ends at the hold point, facing along d (the
// local planner's goal is there). A robot past the wait point that was going goes on (standing in
// the track is the worst choice); one past the hold point that is not going (a go revoked in the
// run-up, a track found late) walks back to the hold point rather than stand where the pacer
// passes a hand's breadth away.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/common/result.hpp"
#include "nav/planning/passing/passing_decision.hpp"

namespace bipednav::planning {

struct BoundedCrossingConfig {
  double robot_radius = 0.3;       // m, footprint circle
  double max_speed = 0.5;          // m/s, the robot's cruise speed (TEB max_vel_x)
  double accel_limit = 0.3;        // m/s², the robot's acceleration (TEB acc_lim_x)
  double turn_rate = 1.0;          // rad/s, the robot's turn rate (TEB max_vel_theta)
  double min_speed = 0.15;         // m/s; slower movers are left to the other rules
  double max_track_length = 4.5;   // m wall to wall; wider crossings: passing_decision's rules
  double wall_clearance = 0.3;     // m, footprint to the wall's first marks on the lane (TEB's
                                   // inflation_dist keeps the band ~0.3 m off a wall's face)
  double max_shift = 1.5;          // m, the largest sideways offset of the lane from the route
  double ramp = 1.0;               // m the lane runs on beyond the leave point
  double wait_gap = 0.0;           // m between the footprint and the track at the wait point
  double run_up = 0.8;             // m before the wait point where the robot holds (to go at speed)
  double go_gap = 0.25;            // m kept from the predicted mover on the run through
  double hysteresis_gap = 0.15;    // m less required once going
  double better_gap = 0.1;         // m more gap for which a go from the hold point waits ...
  double better_within = 1.5;      // s ... when a go this much later (or less) would keep it
  double better_step = 0.5;        // s between the later goes tried
  double speed_margin = 1.05;      // factor on the mover's median measured speed
  double turn_margin = 0.15;       // m short of the track's far end where a pacer not yet timed there turns
  double accel_factor = 0.5;       // fraction of accel_limit the go check counts on
  double memory = 3.0;             // s a lost mover's track is still predicted
  double lookahead = 5.0;          // m of route examined
  double dt = 0.05;                // s between samples of the go check
  double horizon = 15.0;           // s; a run through taking longer is not a go
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const BoundedCrossingConfig& config);

/// A mover's track between walls: its centre turns at a and b, the walls were hit at wall_a
/// beyond a and wall_b beyond b.
struct BoundedTrack {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  Eigen::Vector2d wall_a = Eigen::Vector2d::Zero();
  Eigen::Vector2d wall_b = Eigen::Vector2d::Zero();
};

/// The mover's bounded track on `grid` (header comment), or none; `inflation` is the grid's
/// inscribed radius (m: the robot's footprint radius).
std::optional<BoundedTrack> FindBoundedTrack(const CostGrid& grid, const Mover& mover, double min_speed,
                                             double max_track_length, double inflation);

/// Where on a track's axis (arc length, m) a mover walking at `speed` turned, when it passed
/// s_out heading outwards at t_out and s_back heading back at t_back (s):
/// (s_out + s_back) / 2 ± speed · (t_back − t_out) / 2, + for an excursion towards the axis'
/// positive end. The tracker loses a pacer close to a wall (its cells join the wall's), so its
/// turns are timed from its crossings of the track's midpoint, not seen.
double TurnFromExcursion(double s_out, double t_out, double s_back, double t_back, double speed, bool positive_end);

/// Where a mover walking to and fro on [a, b] at `speed` is after `t` s, starting at `p`
/// (projected onto the segment) towards b when `towards_b`.
Eigen::Vector2d PingPong(const BoundedTrack& track, const Eigen::Vector2d& p, bool towards_b, double speed, double t);

/// The pacer as the go check predicts it: PingPong on `track` from `position` (seen `elapsed`
/// s ago) at `speed`.
struct PacerPrediction {
  BoundedTrack track;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool towards_b = true;
  double speed = 0.0;    // m/s
  double radius = 0.0;   // m
  double elapsed = 0.0;  // s since `position` was seen
};

/// The robot's run along `path` (path[0] = the robot): it stands `start_delay` s (turning), then
/// accelerates from `speed` at `accel` to `max_speed`; the run is through at arc length `s_exit`.
struct RobotRun {
  std::vector<Eigen::Vector2d> path;
  double s_exit = 0.0;       // m
  double speed = 0.0;        // m/s now
  double start_delay = 0.0;  // s
  double accel = 0.0;        // m/s²
  double max_speed = 0.0;    // m/s
  double radius = 0.0;       // m
};

struct RunThrough {
  bool through = false;  // the run reached s_exit within the horizon
  double min_gap = 0.0;  // m, the smallest footprint-to-mover gap on the way (pacer and others)
};

/// The go check's run sampled every dt up to `horizon` s, against the pacer's to-and-fro walk and
/// `others` (the other movers) walking straight on at their velocities.
RunThrough CheckRunThrough(const RobotRun& run, const PacerPrediction& pacer, const std::vector<Mover>& others,
                           double dt, double horizon);

struct BoundedCrossingPlan {
  bool active = false;         // a bounded crossing ahead is being handled
  bool go = false;             // the robot walks through now (else it holds)
  int mover_id = -1;           // the mover last seen on the track (its passing decision is void)
  BoundedTrack track;
  double mover_radius = 0.0;   // m, the pacer's median body radius (the go check's)
  double mover_speed = 0.0;    // m/s, its median walking speed (before speed_margin)
  Eigen::Vector2d turn_a = Eigen::Vector2d::Zero();  // where the go check turns it near a
  Eigen::Vector2d turn_b = Eigen::Vector2d::Zero();  // ... and near b
  double lateral = 0.0;        // m, the lane's offset from the route (left positive)
  double wait_s = 0.0;         // m to the hold point, before or past it
  double lane_heading = 0.0;   // rad, d (world frame)
  double min_gap = -1.0;       // m, the go check's smallest gap (−1 when not run)
  double speed_limit = 0.0;    // m/s: going, the speed of the go's run by now (the robot walks
                               // that run; ahead of it, it would meet the pacer early), else max_speed
  std::vector<Eigen::Vector2d> route;  // the lane while going; ends at the hold point while holding
};

/// One end of a track: where the mover's centre turns and the wall hit beyond it.
struct TrackEnd {
  Eigen::Vector2d turn = Eigen::Vector2d::Zero();
  Eigen::Vector2d wall = Eigen::Vector2d::Zero();
};

class BoundedCrossing {
 public:
  static Result<BoundedCrossing> Create(const BoundedCrossingConfig& config);

  /// One cycle at time `stamp` (s): the route (route[0] = the robot), the robot's heading (rad)
  /// and speed along the route (m/s), the movers and the costmap without them. Inactive (route
  /// unchanged) without a track.
  BoundedCrossingPlan Plan(const std::vector<Eigen::Vector2d>& route, double robot_yaw, double robot_speed,
                           const std::vector<Mover>& movers, const CostGrid& grid, double stamp);
  void Reset() {
    state_.reset();
    lane_end_.reset();
  }
  const BoundedCrossingConfig& config() const { return config_; }

 private:
  explicit BoundedCrossing(const BoundedCrossingConfig& c) : config_(c) {}
  struct State {
    BoundedTrack track;
    Eigen::Vector2d lane_end = Eigen::Vector2d::Zero();  // E: a or b
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the mover when last seen
    bool towards_b = true;
    std::vector<double> speeds;  // m/s, the last walking speeds seen (at most 40; Plan takes the median)
    std::vector<double> radii;   // m, the last radii seen (at most 40; Plan takes the median)
    double seen = 0.0;    // s
    int id = -1;
    bool going = false;
    double go_stamp = 0.0;  // s, when the go was given
    double go_delay = 0.0;  // s the go check let the robot turn before it walks
    double go_speed = 0.0;  // m/s its run started from
    // The last crossing of the track's midpoint seen, and the last excursions beyond it towards
    // a and towards b (out through it and back: TurnFromExcursion times where the pacer turned).
    struct Crossing {
      double stamp = 0.0;                               // s
      Eigen::Vector2d point = Eigen::Vector2d::Zero();  // the midpoint then (the track may change)
      bool towards_b = true;
    };
    struct Excursion {
      Crossing out, back;
    };
    std::optional<Crossing> midpoint;
    std::optional<Excursion> excursion_a, excursion_b;
    std::vector<TrackEnd> ends_a, ends_b;  // found from sightings well away from each (at most 40)
  };
  /// Continues the remembered track with a mover on it (header comment); drops it when unseen
  /// for longer than memory.
  void Continue(const std::vector<Mover>& movers, const CostGrid& grid, double stamp);
  /// Times the pacer's crossing of its track's midpoint (the track: `length` m along the unit
  /// `axis` from a) between its last sighting and one at `position`, `stamp`, and so an
  /// excursion beyond it (header comment).
  void TimeMidpoint(const Eigen::Vector2d& axis, double length, const Eigen::Vector2d& position, double stamp);
  /// Takes up the first bounded track along the route.
  void Start(const std::vector<Eigen::Vector2d>& route_points, const std::vector<Mover>& movers,
             const CostGrid& grid, double stamp);

  BoundedCrossingConfig config_;
  std::optional<State> state_;
  std::optional<Eigen::Vector2d> lane_end_;  // the lane's end while the robot has not passed
};

}  // namespace bipednav::planning
