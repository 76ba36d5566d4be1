// Moving-obstacle tracker: turns the obstacle points of successive depth frames into a few
// tracked objects with a constant-velocity estimate, so that the TEB planner can predict where
// a pedestrian will be (teb_local_planner gets the same from costmap_converter's tracking).
// The paper's maps hold only where obstacles are; without velocities the robot steps in front
// of a pedestrian that then walks into it.
//
// Per Update() (one fused frame of obstacle points, odometry frame, at `stamp`):
//   1. clustering: points are binned into cell_size squares on the x-y plane; 8-connected
//      occupied cells form a cluster; its extent is the largest distance from the mean of its
//      points to a member cell's centre plus half a cell. Its position is the centre of the
//      circle fitted to its points (circle_fit.hpp) when fit_circles, the fit's RMS radial
//      residual is at most max_circle_rms (a LiDAR sweep smears a walking person by up to
//      0.1 s of motion), its radius at most max_cluster_radius, the mean inside it and (given a sensor
//      origin) its centre no nearer the sensor than the mean; the cluster's radius is then the
//      largest of: the fitted radius, sqrt(2) times the points' spread along their principal
//      axis (no circle is narrower), and the distance to a member cell's centre, each plus half
//      a cell (the disc covers the cluster's cells as the extent does about the mean); its body
//      radius is the largest of the first two alone (a person's own size: the covering radius
//      is up to ~0.1 m larger, half a cell and a cell centre's offset from the surface). That is
//      a person's or a post's visible arc, whose mean lies towards the sensor (2r/π: 0.16 m for
//      a 0.25 m cylinder seen from the front), which puts a person that much nearer than they
//      are. Otherwise (a fragment, a flat face) position and both radii are the mean and the extent.
//      Clusters whose extent exceeds max_cluster_radius are structure (walls, large
//      furniture) and are not tracked,
//      nor are straight, thin clusters (the standard deviation across their principal axis under
//      min_thickness: a piece of wall between the shadows of nearer objects slides along the
//      wall as the robot moves; the visible arc of a person or a pole is curved, a box shows a
//      corner), nor clusters of fewer than min_cluster_points points (stray returns) or, when a sensor
//      origin is given, clusters whose mean is farther than max_range from it (a wall cut by the sensor's
//      range limit, or seen between the shadows of nearer objects, leaves fragments that slide
//      as the robot moves);
//   2. association: each track's position, predicted to `stamp` with its velocity, takes the
//      nearest unclaimed cluster within `gate` + max_speed · dt (greedy, nearest pairs first);
//      unclaimed clusters start new tracks; tracks unseen for longer than max_coast seconds are
//      dropped;
//   3. estimation: the velocity is the least-squares slope of the track's positions over its
//      last `history` seconds (x and y separately); the position is that line's value at the
//      newest stamp.
// A track is reported as moving once it has at least min_hits observations spanning at least
// min_history seconds, its speed is at least min_speed (and at most max_speed), the RMS
// distance of its positions from the fitted line is at most max_fit_residual (it moves like
// one rigid object; a fragment that grows and shrinks does not) and its net displacement since
// it started is at least min_travel: a static object whose visible part shifts as the robot
// moves (the centroid of a cylinder's visible arc, a box edge entering the view) drifts a few
// centimetres, not tens. Deterministic: no randomness, ties broken by track id.
// Units: metres, seconds; frame: odometry (x-y plane).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <vector>

#include "nav/common/result.hpp"
#include "nav/perception/point_types.hpp"

namespace bipednav::perception {

struct MovingObstacleTrackerConfig {
  double cell_size = 0.1;           // m, clustering raster
  double max_cluster_radius = 0.6;  // m; wider clusters are structure, never tracked
  double gate = 0.3;                // m around the predicted position
  double max_speed = 2.0;           // m/s; also widens the gate by max_speed · dt
  int min_cluster_points = 8;       // fewer points: not tracked
  double min_thickness = 0.025;     // m, std-dev across the principal axis; thinner: a wall piece
  double max_range = 6.0;           // m from the sensor origin (Update with an origin); <= 0: any
  double max_fit_residual = 0.06;   // m, RMS of the positions about the fitted line
  double max_coast = 0.5;           // s unseen before a track is dropped
  double history = 1.0;             // s of positions in the velocity fit
  double min_history = 0.4;         // s spanned before a track may be reported
  int min_hits = 4;                 // observations before a track may be reported
  double min_speed = 0.15;          // m/s; slower tracks are static
  double min_travel = 0.25;         // m net displacement since the track started
  bool fit_circles = true;          // cluster position and radius from a circle fit (step 1)
  double max_circle_rms = 0.08;     // m, RMS radial residual above which a cluster keeps its mean
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const MovingObstacleTrackerConfig& config);

/// One tracked object, odometry frame.
struct TrackedObstacle {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, at `stamp`
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  double radius = 0.0;                                 // m, of the newest cluster (covering its cells)
  double body_radius = 0.0;                            // m, of the newest cluster's body (≤ radius)
  double stamp = 0.0;                                  // s, of the newest observation
  int hits = 0;
};

class MovingObstacleTracker {
 public:
  /// Validates: every length and duration > 0, min_history <= history, min_hits >= 2,
  /// min_cluster_points >= 1, 0 <= min_speed < max_speed, min_travel >= 0, max_fit_residual > 0,
  /// min_thickness >= 0.
  static Result<MovingObstacleTracker> Create(const MovingObstacleTrackerConfig& config);

  /// Consumes one frame's obstacle points (odometry frame) taken at `stamp` (s, increasing;
  /// a frame not newer than the previous one is ignored), optionally with the sensor's origin
  /// (odometry frame x-y) for the max_range rule.
  void Update(const PointList& obstacle_points, double stamp);
  void Update(const PointList& obstacle_points, double stamp, const Eigen::Vector2d& sensor_origin);

  /// The tracks that pass the moving rules above, by id.
  std::vector<TrackedObstacle> Moving() const;
  /// Every live track (moving or not), by id; for tests and visualisation.
  std::vector<TrackedObstacle> Tracks() const;

  const MovingObstacleTrackerConfig& config() const { return config_; }

  struct Cluster {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m: the fitted circle's centre, else the mean
    double radius = 0.0;                                 // m: covering about the fitted centre, else extent_radius
    double body_radius = 0.0;  // m: the fitted radius (or sqrt(2) spread, the larger), else extent_radius
    int points = 0;
    double thickness = 0.0;  // m, std-dev of the points across the principal axis (x-y)
    double spread = 0.0;     // m, std-dev of the points along the principal axis
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();      // m, the points' mean
    double extent_radius = 0.0;  // m, largest distance from the mean to a member cell's centre + half a cell
    bool fitted = false;         // position and radius are the fitted circle's
  };
  /// Step 1 alone (every cluster, wide ones included), ordered by their lowest cell; without a
  /// sensor origin (odometry frame x-y) a circle is not refused for lying nearer to it.
  std::vector<Cluster> ClusterPoints(const PointList& points, const Eigen::Vector2d* sensor_origin = nullptr) const;

 private:
  struct Track {
    TrackedObstacle state;
    Eigen::Vector2d first_position = Eigen::Vector2d::Zero();
    std::deque<std::pair<double, Eigen::Vector2d>> samples;  // (stamp, cluster position)
    double fit_rms = 0.0;  // m, RMS of the samples about the fitted line
  };
  explicit MovingObstacleTracker(const MovingObstacleTrackerConfig& config) : config_(config) {}
  bool IsMoving(const Track& t) const;
  void Fit(Track* t) const;
  void UpdateImpl(const PointList& obstacle_points, double stamp, const Eigen::Vector2d* sensor_origin);

  MovingObstacleTrackerConfig config_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  double last_stamp_ = -1e300;
};

}  // namespace bipednav::perception
