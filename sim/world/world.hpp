// The MuJoCo world of one scenario: the Digit model with the scenario's ground, walls and
// obstacles (see world_xml.hpp). Owns mjModel/mjData. Nothing is integrated dynamically: the
// robot's base and joints are posed kinematically from the walking controller, obstacles are
// posed from their schedules (a pure function of time), then Forward() runs MuJoCo's kinematics
// and collision detection.
// Absent obstacles (before `appear` or after `vanish`) are parked far below the floor, where no
// sensor ray and no robot geom can reach them.
// Forward() keeps kinematics and collision detection flat in the number of static obstacles: the
// static bodies' geoms are posed once, and before mj_collision, every world geom whose
// axis-aligned box, grown by both margins, does not overlap the box around the robot's collision
// geoms (their bounding spheres) has its collision bits cleared for that call (restored when it
// comes near); with none near, mj_collision is skipped. Such a geom is farther than the margin
// from every robot geom, where MuJoCo makes no contact, so the contacts are exactly those of the
// full model (tests/sim/world_test.cpp compares them).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/scenario/obstacle_motion.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/point_grid.hpp"

namespace bipednav::sim {

class World {
 public:
  /// Builds the world from a scenario and the robot model file (models/digit.xml).
  static Result<std::unique_ptr<World>> Create(const Scenario& scenario, const std::string& robot_mjcf_path);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return model_; }
  const mjData* data() const { return data_; }
  const Scenario& scenario() const { return scenario_; }

  /// Poses every obstacle at sim time t (the states of their schedules, StateAt).
  void SetObstacleTime(double t);
  /// Poses every obstacle in the given states (scenario order; e.g. reactive pedestrians) at
  /// sim time t (the data's time, which the renderers read).
  void SetObstacleStates(const std::vector<ObstacleState>& states, double t);
  /// The obstacles' current states (scenario order), as last set.
  const std::vector<ObstacleState>& obstacle_states() const { return obstacle_states_; }
  /// Poses the robot: base (pelvis) pose in the world and named joint angles (rad).
  void SetRobotPose(const Eigen::Isometry3d& base_in_world, const std::vector<std::pair<std::string, double>>& joints);
  /// Kinematics and collision detection (skipped, with no contacts, while no world collider is
  /// near the robot and nothing else can touch it); throws MujocoError on a MuJoCo error. The
  /// kinematics leave out the static world body's geoms (walls, static obstacles), posed once
  /// at construction: MuJoCo would recompute their unchanging poses every step, which grew the
  /// step with the number of obstacles (mj_kinematics runs over m->ngeom, so the model's geom
  /// count is lowered to the moving geoms for that call).
  void Forward();

  /// World pose of a site (sensor mount), after Forward().
  Eigen::Isometry3d SitePose(int site_id) const;
  int SiteId(const std::string& name) const;
  /// False for the body of an obstacle that is absent now (before `appear`, after `vanish`).
  bool BodyPresent(int body_id) const;
  /// Number of robot–obstacle/wall contacts after Forward() (every contact is a collision).
  int RobotContacts() const { return data_->ncon; }
  /// MuJoCo warnings raised by the data so far (d->warning counters), as text.
  std::vector<std::string> DataWarnings() const;

  static constexpr double kParkedZ = -100.0;  // m, where absent obstacles wait

 private:
  World(const Scenario& s, mjModel* m, mjData* d);
  Scenario scenario_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::vector<int> obstacle_mocap_;  // per scenario obstacle: mocap index, or -1 if static
  std::vector<int> obstacle_body_;   // per scenario obstacle: its mocap body, or -1
  std::vector<char> body_absent_;               // per body: 1 for an absent obstacle's (parked) body
  std::vector<ObstacleState> obstacle_states_;  // per scenario obstacle
  int moving_geoms_ = 0;   // geoms [0, moving_geoms_) are posed each Forward(); the rest, the
                           // static bodies' (world_xml.hpp), once at construction
  int moving_bodies_ = 0;  // bodies [0, moving_bodies_) likewise (the static bodies are the last)
  struct Collider {
    int geom;
    int contype, conaffinity;  // as compiled
    Eigen::Vector3d half;      // half extents of the geom's box in its own frame (m)
    Eigen::Vector3d extent;    // half extents of its world box, for static geoms (posed once)
  };
  std::vector<Collider> world_colliders_;  // group-0 geoms (not planes) that can touch the robot
  // Of those, the static bodies' (posed once) up to kStaticGridCell in half extent: their centres
  // in a grid, the largest half extent of their world boxes (plus margin) and which of them have
  // their bits on (all, as compiled, until the first EnableNearColliders). Larger static ones
  // (walls) are tested every step.
  static constexpr double kStaticGridCell = 2.0;          // m
  std::vector<int> moving_colliders_, static_colliders_;  // indices into world_colliders_
  std::vector<int> large_static_colliders_;               // likewise
  PointGrid static_grid_{{}, kStaticGridCell};           // indexed like static_colliders_
  double static_reach_ = 0.0;                             // m
  std::vector<int> static_enabled_;                       // indices into static_colliders_
  std::vector<char> static_near_;                         // per static collider, scratch
  std::vector<int> robot_colliders_;       // geoms of other groups with collision bits
  bool only_world_touches_robot_ = true;   // no robot collider matches a geom outside world_colliders_
  /// Enables the collision bits of the world colliders near the robot only; whether any is.
  bool EnableNearColliders();
  /// Half extents (m) of a collider's world box, from its pose in data_.
  Eigen::Vector3d WorldHalfExtents(const Collider& c) const;
  /// Sets a collider's bits on (as compiled) or off.
  void SetColliderBits(const Collider& c, bool on);
  int base_qpos_ = 0;                // qpos address of the base free joint
};

}  // namespace bipednav::sim
