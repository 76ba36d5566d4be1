// The world: mocap obstacles follow their waypoint schedules (once, loop, pingpong), appear and
// vanish on time (also for the sensors), and the safety monitor counts collisions from MuJoCo's
// contacts and measures clearance against analytic distances.
#include <cmath>
#include <random>
#include <set>
#include <sstream>

#include "sim/core/simulation.hpp"
#include "sim/walker/standin_walker.hpp"
#include "sim/world/world_xml.hpp"
#include "backend_params.hpp"
#include "sim_test_util.hpp"

namespace bipednav::sim {
namespace {

using testing::kModelPath;
using testing::ScenarioFromYaml;

constexpr const char* kMovers = R"(
name: movers
duration: 60
world:
  obstacles:
    - {shape: cylinder, radius: 0.2, height: 1.0, motion: {waypoints: [[2, 0], [4, 0]], speed: 0.5, start: 1.0, mode: once}}
    - {shape: cylinder, radius: 0.2, height: 1.0, motion: {waypoints: [[0, 4], [2, 4], [2, 6]], speed: 1.0, mode: loop}}
    - {shape: box, size: [0.4, 0.4], height: 1.0, motion: {waypoints: [[-3, 0], [-3, 2]], speed: 0.5, mode: pingpong}}
    - {shape: cylinder, xy: [6, 6], radius: 0.3, height: 1.0, appear: 2.0, vanish: 5.0}
robot: {start: [0.0, -3.0, 0.0]}
goals: [{time: 0, pose: [1.0, -3.0, 0.0]}]
)";

class WorldTest : public testing::MujocoTest {};

Eigen::Vector3d GeomPos(const World& w, const std::string& name) {
  const int g = mj_name2id(w.model(), mjOBJ_GEOM, name.c_str());
  EXPECT_GE(g, 0) << name;
  const double* p = w.data()->geom_xpos + 3 * g;
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

TEST_F(WorldTest, MocapObstaclesFollowTheirSchedules) {
  auto world = World::Create(ScenarioFromYaml(kMovers), kModelPath);
  ASSERT_TRUE(world.ok()) << world.error();
  World& w = **world;
  struct Expect { double t; int obstacle; double x, y; };
  // Hand-computed from the schedules above.
  const Expect cases[] = {
      {0.0, 0, 2.0, 0.0}, {1.0, 0, 2.0, 0.0}, {3.0, 0, 3.0, 0.0}, {5.0, 0, 4.0, 0.0}, {50.0, 0, 4.0, 0.0},
      // loop: closed length 2 + 2 + sqrt(8) = 6.828; at t = 3: on the 2nd segment (2, 5)
      {1.0, 1, 1.0, 4.0}, {3.0, 1, 2.0, 5.0}, {6.828427125 + 1.0, 1, 1.0, 4.0},
      // pingpong: period 8 s; t = 2 -> (−3, 1); t = 5 -> going back, at (−3, 1.5)
      {2.0, 2, -3.0, 1.0}, {5.0, 2, -3.0, 1.5}, {8.0, 2, -3.0, 0.0}, {12.0, 2, -3.0, 2.0},
  };
  for (const Expect& e : cases) {
    w.SetObstacleTime(e.t);
    w.Forward();
    const Eigen::Vector3d p = GeomPos(w, "obstacle_" + std::to_string(e.obstacle));
    EXPECT_NEAR(p.x(), e.x, 1e-6) << "t=" << e.t << " obstacle " << e.obstacle;
    EXPECT_NEAR(p.y(), e.y, 1e-6) << "t=" << e.t << " obstacle " << e.obstacle;
    EXPECT_NEAR(p.z(), 0.5, 1e-9);
  }
}

// Every ray backend: the vanishing obstacle is seen only while present; a moving one is seen where
// its schedule puts it (embree re-poses its instance, never rebuilding the static BVH).
class WorldBackendTest : public testing::MujocoTest, public ::testing::WithParamInterface<RayBackend> {};

TEST_P(WorldBackendTest, ObstaclesAppearVanishAndMoveForTheSensorsToo) {
  auto world = World::Create(ScenarioFromYaml(kMovers), kModelPath);
  ASSERT_TRUE(world.ok()) << world.error();
  World& w = **world;
  auto caster = MakeRayCaster(GetParam(), w, 1);
  ASSERT_TRUE(caster.ok()) << caster.error();
  const std::vector<Ray> rays = {Ray{Eigen::Vector3d(6.0, 3.0, 0.5), Eigen::Vector3d(0.0, 1.0, 0.0)},
                                 Ray{Eigen::Vector3d(3.0, -2.0, 0.5), Eigen::Vector3d(0.0, 1.0, 0.0)}};
  std::vector<double> range;
  for (double t : {0.0, 1.99, 2.0, 3.0, 4.99, 5.0, 9.0}) {
    w.SetObstacleTime(t);
    w.Forward();
    (*caster)->Cast(rays, 100.0, range);
    const bool present = t >= 2.0 && t < 5.0;
    if (present) {
      EXPECT_NEAR(range[0], 2.7, 1e-9) << "t=" << t;
    } else {
      EXPECT_EQ(range[0], kNoHit) << "t=" << t;
    }
    // obstacle 0 crosses x = 3 at t = 3 (from x = 2 at t = 1 at 0.5 m/s)
    if (t == 3.0) {
      EXPECT_NEAR(range[1], 1.8, 1e-9);
    } else {
      EXPECT_EQ(range[1], kNoHit) << "t=" << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, WorldBackendTest,
                         testing::kAllRayBackends, testing::RayBackendName);

TEST_F(WorldTest, WalkingIntoAWallIsOneCollisionAndClearanceShrinksToZero) {
  const Scenario s = ScenarioFromYaml(R"(
name: wall_ahead
duration: 30
world: {walls: [[-3, -3], [1.5, 3]]}
robot: {start: [0.0, 0.0, 0.0]}
goals: [{time: 0, pose: [1.0, 0.0, 0.0]}]
)");
  StandInWalkerConfig wc;
  wc.gait.sway_amplitude = wc.gait.bob_amplitude = wc.gait.roll_amplitude = 0.0;
  auto walker = StandInWalker::Create(wc, s.robot.start, 0.0);
  SimulationConfig c;
  c.robot_mjcf = kModelPath;
  c.sensors.lidar.enabled = c.sensors.depth_front.enabled = c.sensors.depth_rear.enabled = false;
  auto sim = Simulation::Create(s, c, std::make_unique<StandInWalker>(*walker));
  ASSERT_TRUE(sim.ok()) << sim.error();
  Simulation& S = **sim;
  // Standing still at the origin, the nearest wall is x = 1.5: the front-most collision geometry
  // (forearm capsule tip at x = 0.15 + 0.035 when the arms hang) is 1.5 - 0.185 = 1.315 m away.
  S.Step(Twist2D{});
  EXPECT_NEAR(S.safety().current_clearance(), 1.315, 0.01);
  EXPECT_EQ(S.safety().collisions(), 0);
  double before_contact = S.safety().current_clearance();
  for (int k = 0; k < 2000 && S.safety().collisions() == 0; ++k) {
    before_contact = S.safety().current_clearance();
    S.Step(Twist2D{0.5, 0.0, 0.0});
  }
  EXPECT_EQ(S.safety().collisions(), 1);
  EXPECT_EQ(S.safety().min_clearance(), 0.0);
  // MuJoCo's contact and the analytic clearance agree: one step (2.5 mm) before the contact the
  // clearance was already within a few millimetres of zero. The swinging arms reach further
  // forward than the hanging ones, so the contact happens a little before x = 1.315.
  EXPECT_LT(before_contact, 0.01);
  EXPECT_GT(S.controller().PlanarPose().x, 1.315 - 0.15);
  EXPECT_LT(S.controller().PlanarPose().x, 1.315 + 0.005);
  EXPECT_NEAR(S.safety().path_length(), S.controller().PlanarPose().x, 1e-6);
  for (int k = 0; k < 50; ++k) S.Step(Twist2D{0.5, 0.0, 0.0});  // pushing on (arms swinging in and out): same episode
  EXPECT_EQ(S.safety().collisions(), 1);
}


// Far obstacles change neither MuJoCo's contacts (Forward() clears the collision bits of geoms that
// cannot reach the robot) nor the clearance (SafetyMonitor skips obstacles that cannot be the
// nearest): both against references that see every obstacle, at robot poses all over a random
// field of cylinders and boxes, touching ones included. Every geom's pose after Forward() (which
// poses the static ones once, at construction) equals a full mj_kinematics pass.
TEST_F(WorldTest, FarObstaclesChangeNeitherContactsNorClearance) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-4.0, 4.0), r(0.05, 0.4), yaw(-1.5, 1.5), h(0.2, 1.5);
  std::string yaml = "name: field\nduration: 10\nworld:\n  walls: [[-6, -6], [6, 6]]\n  obstacles:\n";
  std::vector<std::string> obstacles;
  for (int i = 0; i < 40; ++i) {
    std::ostringstream o;
    if (i % 3 == 0) {
      o << "    - {shape: box, xy: [" << u(rng) << ", " << u(rng) << "], size: [" << 2 * r(rng) << ", " << 2 * r(rng)
        << "], yaw: " << yaw(rng) << ", height: " << h(rng) << "}\n";
    } else {
      o << "    - {shape: cylinder, xy: [" << u(rng) << ", " << u(rng) << "], radius: " << r(rng) << ", height: 1.5}\n";
    }
    obstacles.push_back(o.str());
  }
  const std::string tail = "robot: {start: [-5.5, -5.5, 0.0]}\ngoals: [{time: 0, pose: [-5.0, -5.5, 0.0]}]\n";
  std::string all = yaml;
  for (const std::string& o : obstacles) all += o;
  auto world = World::Create(ScenarioFromYaml(all + tail), kModelPath);
  ASSERT_TRUE(world.ok()) << world.error();
  World& w = **world;
  std::vector<std::unique_ptr<World>> singles;  // one world per obstacle (walls in each)
  for (const std::string& o : obstacles) {
    auto single = World::Create(ScenarioFromYaml(yaml + o + tail), kModelPath);
    ASSERT_TRUE(single.ok()) << single.error();
    singles.push_back(std::move(*single));
  }
  mjModel* full = mj_copyModel(nullptr, w.model());  // every collision bit as compiled
  mjData* ref = mj_makeData(full);
  mjData* posed = mj_makeData(full);
  int touching = 0, compared = 0;
  for (int k = 0; k < 400; ++k) {
    const Pose2D p{u(rng), u(rng), 3.0 * yaw(rng)};
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(p.x, p.y, 1.0);
    base.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    w.SetObstacleTime(0.0);
    w.SetRobotPose(base, {});
    w.Forward();
    // The static geoms, posed once and left out of Forward()'s kinematics, are where a full
    // pass over every geom puts them (to rounding: the second pass starts from the quaternions
    // the first one normalised).
    mj_copyData(posed, full, w.data());
    mj_kinematics(full, posed);
    for (int b = 0; b < full->nbody; ++b) {
      for (int i = 0; i < 3; ++i) ASSERT_NEAR(w.data()->xpos[3 * b + i], posed->xpos[3 * b + i], 1e-12) << "body " << b;
      for (int i = 0; i < 9; ++i) ASSERT_NEAR(w.data()->xmat[9 * b + i], posed->xmat[9 * b + i], 1e-12) << "body " << b;
    }
    for (int g = 0; g < full->ngeom; ++g) {
      for (int i = 0; i < 3; ++i) ASSERT_NEAR(w.data()->geom_xpos[3 * g + i], posed->geom_xpos[3 * g + i], 1e-12) << "geom " << g;
      for (int i = 0; i < 9; ++i) ASSERT_NEAR(w.data()->geom_xmat[9 * g + i], posed->geom_xmat[9 * g + i], 1e-12) << "geom " << g;
    }
    mj_copyData(ref, full, w.data());
    mj_collision(full, ref);
    ASSERT_EQ(w.RobotContacts(), ref->ncon) << "pose " << k;
    for (int c = 0; c < ref->ncon; ++c) {
      EXPECT_EQ(w.data()->contact[c].geom1, ref->contact[c].geom1);
      EXPECT_EQ(w.data()->contact[c].geom2, ref->contact[c].geom2);
      EXPECT_EQ(w.data()->contact[c].dist, ref->contact[c].dist);
    }
    touching += ref->ncon > 0;
    if (ref->ncon > 0) continue;
    SafetyMonitor monitor(w);
    monitor.Sample(w, 0.0, p, Eigen::Vector2d::Zero());
    double nearest = INFINITY;
    for (auto& single : singles) {
      single->SetObstacleTime(0.0);
      single->SetRobotPose(base, {});
      single->Forward();
      SafetyMonitor one(*single);
      one.Sample(*single, 0.0, p, Eigen::Vector2d::Zero());
      nearest = std::min(nearest, one.current_clearance());
    }
    EXPECT_EQ(monitor.current_clearance(), nearest) << "pose " << k;
    ++compared;
  }
  mj_deleteData(ref);
  mj_deleteData(posed);
  mj_deleteModel(full);
  EXPECT_GT(touching, 10);
  EXPECT_GT(compared, 100);
}

// Grazing approaches: the robot walks up to a cylinder, a turned box and a wall in 5 mm steps, at
// several headings, and at every step Forward()'s contacts (far geoms' bits cleared by their
// boxes) are MuJoCo's full pass's, through the first touch and beyond it.
TEST_F(WorldTest, ContactsMatchTheFullPassThroughEveryFirstTouch) {
  const std::string yaml =
      "name: graze\nduration: 10\nworld:\n  walls: [[-6, -6], [6, 6]]\n  obstacles:\n"
      "    - {shape: cylinder, xy: [2.0, 0.0], radius: 0.15, height: 1.8}\n"
      "    - {shape: box, xy: [-2.0, 2.5], size: [0.6, 0.3], yaw: 0.7, height: 0.8}\n"
      "robot: {start: [0.0, 0.0, 0.0]}\ngoals: [{time: 0, pose: [1.0, 0.0, 0.0]}]\n";
  auto world = World::Create(ScenarioFromYaml(yaml), kModelPath);
  ASSERT_TRUE(world.ok()) << world.error();
  World& w = **world;
  mjModel* full = mj_copyModel(nullptr, w.model());
  mjData* ref = mj_makeData(full);
  const Eigen::Vector2d targets[] = {{2.0, 0.0}, {-2.0, 2.5}, {0.0, 6.0}};
  int first_touches = 0;
  for (const Eigen::Vector2d& target : targets) {
    for (const double heading : {0.0, 0.8, 1.6, 2.9}) {
      bool touched = false;
      for (double d = 2.0; d > 0.1; d -= 0.005) {
        const Eigen::Vector2d at = target - d * (target.normalized());
        Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
        base.translation() = Eigen::Vector3d(at.x(), at.y(), 1.0);
        base.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        w.SetObstacleTime(0.0);
        w.SetRobotPose(base, {});
        w.Forward();
        mj_copyData(ref, full, w.data());
        mj_collision(full, ref);
        ASSERT_EQ(w.RobotContacts(), ref->ncon) << "target " << target.transpose() << " heading " << heading << " d " << d;
        for (int c = 0; c < ref->ncon; ++c) {
          ASSERT_EQ(w.data()->contact[c].geom1, ref->contact[c].geom1);
          ASSERT_EQ(w.data()->contact[c].geom2, ref->contact[c].geom2);
        }
        if (!touched && ref->ncon > 0) ++first_touches;
        touched = touched || ref->ncon > 0;
      }
    }
  }
  mj_deleteData(ref);
  mj_deleteModel(full);
  EXPECT_EQ(first_touches, 12);  // every approach reached its obstacle
}

// The walls and static obstacles are tiled into static bodies (world_xml.hpp): each body holds
// the geoms whose centre lies in one kStaticTileSize square, no square is split over two bodies,
// every static geom is in one, moving obstacles are in none, and the static bodies (welded to the
// world) and their geoms are the model's last, as Forward() needs.
TEST_F(WorldTest, StaticGeomsAreTiledIntoOneBodyPerSquare) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-15.0, 15.0);
  std::ostringstream yaml;
  yaml << "name: tiles\nduration: 10\nworld:\n  walls: [[-16, -16], [16, 16]]\n  obstacles:\n";
  for (int i = 0; i < 120; ++i)
    yaml << "    - {shape: cylinder, xy: [" << u(rng) << ", " << u(rng) << "], radius: 0.2, height: 1.5}\n";
  yaml << "    - {shape: cylinder, radius: 0.2, height: 1.0, motion: {waypoints: [[2, 0], [4, 0]], speed: 0.5}}\n";
  yaml << "robot: {start: [0.0, -3.0, 0.0]}\ngoals: [{time: 0, pose: [1.0, -3.0, 0.0]}]\n";
  auto world = World::Create(ScenarioFromYaml(yaml.str()), kModelPath);
  ASSERT_TRUE(world.ok()) << world.error();
  const mjModel* m = (*world)->model();
  const int first = mj_name2id(m, mjOBJ_BODY, "static_world_0");
  ASSERT_GE(first, 0);
  std::set<std::pair<long, long>> squares;
  int static_geoms = 0;
  for (int b = first; b < m->nbody; ++b) {
    EXPECT_EQ(std::string(mj_id2name(m, mjOBJ_BODY, b)), "static_world_" + std::to_string(b - first));
    EXPECT_EQ(m->body_weldid[b], 0);
    EXPECT_EQ(m->body_geomadr[b], m->body_geomadr[first] + static_geoms);
    std::set<std::pair<long, long>> mine;
    for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      // Geoms are placed in the body's frame, which is the world's: their pos is their centre.
      mine.emplace(static_cast<long>(std::floor(m->geom_pos[3 * g + 1] / kStaticTileSize)),
                   static_cast<long>(std::floor(m->geom_pos[3 * g] / kStaticTileSize)));
    }
    ASSERT_EQ(mine.size(), 1u) << "body " << b;
    EXPECT_TRUE(squares.insert(*mine.begin()).second) << "a square split over two bodies";
    static_geoms += m->body_geomnum[b];
  }
  EXPECT_EQ(static_geoms, 4 + 120);  // the four walls and every static obstacle
  EXPECT_EQ(m->body_geomadr[first] + static_geoms, m->ngeom);
  EXPECT_GT(squares.size(), 30u);  // 120 trees over 30 x 30 m: many squares
  const int mover = mj_name2id(m, mjOBJ_GEOM, "obstacle_120");
  ASSERT_GE(mover, 0);
  EXPECT_LT(m->geom_bodyid[mover], first);
}

}  // namespace
}  // namespace bipednav::sim
