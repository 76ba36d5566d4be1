// Safety metrics of a run, from the MuJoCo world after each World::Forward():
// - collisions: number of collision episodes: "the robot touches an obstacle or wall" as
//   reported by MuJoCo's collision detection (World::RobotContacts()); contacts less than
//   kEpisodeGap seconds after the last one belong to the same episode (swinging arms touch and
//   release a wall several times while the robot pushes against it);
// - min clearance: the smallest planar distance between the robot's collision geometry
//   (group-1 geoms: capsules and spheres as stadiums/circles, boxes and cylinders by their
//   bounding circle in the plane) and any present obstacle or wall whose height overlaps the
//   geom's height range; metres, 0 when touching;
// - fault of each collision episode: robot_at_fault / obstacle_at_fault (social_metrics.hpp);
// - path length: the travelled length of the robot's gait-free planar pose (metres).
#pragma once

#include <limits>
#include <vector>

#include "nav/common/pose2d.hpp"
#include "sim/scenario/obstacle_motion.hpp"
#include "sim/world/point_grid.hpp"
#include "sim/world/world.hpp"

namespace bipednav::sim {

class SafetyMonitor {
 public:
  static constexpr double kEpisodeGap = 1.0;  // s
  explicit SafetyMonitor(const World& world);

  /// Samples the world at sim time t (obstacles posed at t, Forward() done), the robot's
  /// planar pose and its planar velocity (world frame, m/s; judges the fault of a contact).
  void Sample(const World& world, double t, const Pose2D& planar_pose, const Eigen::Vector2d& velocity);

  int collisions() const { return collisions_; }
  /// The collision episodes split by fault at their first contact (social_metrics.hpp).
  int robot_at_fault() const { return robot_at_fault_; }
  int obstacle_at_fault() const { return obstacle_at_fault_; }
  bool in_collision() const { return in_collision_; }
  double min_clearance() const { return min_clearance_; }
  double current_clearance() const { return current_clearance_; }
  double path_length() const { return path_length_; }

 private:
  double Clearance(const World& world);

  struct Candidate {
    std::size_t index;    // scenario obstacle
    double bound;         // its bounding radius in the plane (m)
    double height;        // m
    ObstacleState state;  // at the sample's time
    double gap_sq;        // squared planar distance of its centre from the robot's (m^2)
  };
  std::vector<int> robot_geoms_;
  static constexpr double kFixedGridCell = 2.0;  // m
  std::vector<Candidate> fixed_;       // obstacles that never move, appear or vanish
  PointGrid fixed_grid_{{}, kFixedGridCell};  // their centres
  double max_fixed_bound_ = 0.0;       // their largest bounding radius (m)
  std::vector<Candidate> scheduled_;   // the others (state from their schedule each sample)
  std::vector<Candidate> candidates_;  // scratch of Clearance()
  int collisions_ = 0;
  int robot_at_fault_ = 0, obstacle_at_fault_ = 0;
  bool in_collision_ = false;
  double min_clearance_ = std::numeric_limits<double>::infinity();
  double current_clearance_ = std::numeric_limits<double>::infinity();
  double path_length_ = 0.0;
  bool has_last_ = false;
  double last_contact_time_ = -1e18;
  Pose2D last_;
};

}  // namespace bipednav::sim
