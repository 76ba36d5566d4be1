#include "sim/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/scenario/obstacle_motion.hpp"
#include "sim/world/collision_bits.hpp"
#include "sim/world/mujoco_messages.hpp"
#include "sim/world/world_xml.hpp"

namespace bipednav::sim {
namespace {

Result<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return MakeError(path + ": cannot read the robot model");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr double kNearPadding = 1e-6;  // m, added to every reach of EnableNearColliders

// Half extents (m) of a geom's box in its own frame; other types than these primitives: their
// bounding sphere.
Eigen::Vector3d GeomHalfExtents(const mjModel* m, int g) {
  const double* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return Eigen::Vector3d::Constant(s[0]);
    case mjGEOM_CAPSULE: return Eigen::Vector3d(s[0], s[0], s[0] + s[1]);
    case mjGEOM_CYLINDER: return Eigen::Vector3d(s[0], s[0], s[1]);
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID: return Eigen::Vector3d(s[0], s[1], s[2]);
    default: return Eigen::Vector3d::Constant(m->geom_rbound[g]);
  }
}

}  // namespace

Result<std::unique_ptr<World>> World::Create(const Scenario& scenario, const std::string& robot_mjcf_path) {
  InstallMujocoMessageHandlers();
  auto robot = ReadFile(robot_mjcf_path);
  if (!robot) return MakeError(robot.error());
  auto xml = BuildWorldXml(scenario, *robot);
  if (!xml) return MakeError(robot_mjcf_path + ": " + xml.error());
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* kName = "bipednav_world.xml";
  if (mj_makeEmptyFileVFS(&vfs, kName, static_cast<int>(xml->size())) != 0) {
    return MakeError("cannot allocate the MuJoCo virtual file for the world");
  }
  std::copy(xml->begin(), xml->end(), static_cast<char*>(vfs.filedata[vfs.nfile - 1]));
  char error[1024] = {0};
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(kName, &vfs, error, sizeof(error));
  } catch (const MujocoError& e) {
    mj_deleteVFS(&vfs);
    return MakeError(std::string("building the world of ") + scenario.source + ": " + e.what());
  }
  mj_deleteVFS(&vfs);
  if (!m) return MakeError(std::string("building the world of ") + scenario.source + ": " + error);
  mjData* d = mj_makeData(m);
  std::unique_ptr<World> world(new World(scenario, m, d));
  world->SetObstacleTime(0.0);
  return world;
}

World::World(const Scenario& s, mjModel* m, mjData* d) : scenario_(s), model_(m), data_(d) {
  obstacle_mocap_.assign(s.obstacles.size(), -1);
  obstacle_body_.assign(s.obstacles.size(), -1);
  body_absent_.assign(m->nbody, 0);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const int body = mj_name2id(m, mjOBJ_BODY, ("obstacle_" + std::to_string(i)).c_str());
    if (body >= 0) {
      obstacle_mocap_[i] = m->body_mocapid[body];
      obstacle_body_[i] = body;
    }
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    if (m->geom_group[g] != kWorldGeomGroup) {
      robot_colliders_.push_back(g);
    } else if (m->geom_type[g] != mjGEOM_PLANE) {
      world_colliders_.push_back(
          Collider{g, m->geom_contype[g], m->geom_conaffinity[g], GeomHalfExtents(m, g), Eigen::Vector3d::Zero()});
    }
  }
  // Whether a robot collider's bits match those of any geom other than the world colliders
  // (another robot geom, a plane): then contacts are possible without a world collider near.
  std::vector<char> toggled(static_cast<std::size_t>(m->ngeom), 0);
  for (const Collider& c : world_colliders_) toggled[static_cast<std::size_t>(c.geom)] = 1;
  for (int r : robot_colliders_) {
    for (int g = 0; g < m->ngeom; ++g) {
      if (g == r || toggled[static_cast<std::size_t>(g)]) continue;
      if ((m->geom_contype[r] & m->geom_conaffinity[g]) || (m->geom_contype[g] & m->geom_conaffinity[r]))
        only_world_touches_robot_ = false;
    }
  }
  const int joint = mj_name2id(m, mjOBJ_JOINT, "base_free");
  base_qpos_ = joint >= 0 ? m->jnt_qposadr[joint] : 0;
  // The static bodies' geoms are the model's last (world_xml.hpp): pose them once here.
  moving_geoms_ = m->ngeom;
  moving_bodies_ = m->nbody;
  const int first = mj_name2id(m, mjOBJ_BODY, (std::string(kStaticWorldBodyPrefix) + "0").c_str());
  if (first >= 0 && m->body_geomnum[first] > 0) {
    bool last_and_static = true;
    int geoms = 0;
    for (int b = first; b < m->nbody; ++b) {
      last_and_static = last_and_static && m->body_weldid[b] == 0 && m->body_geomadr[b] == m->body_geomadr[first] + geoms;
      geoms += m->body_geomnum[b];
    }
    for (int j = 0; j < m->njnt; ++j) last_and_static = last_and_static && m->jnt_bodyid[j] < first;
    for (int i = 0; i < m->nsite; ++i) last_and_static = last_and_static && m->site_bodyid[i] < first;
    if (last_and_static && m->body_geomadr[first] + geoms == m->ngeom) {
      moving_geoms_ = m->body_geomadr[first];
      moving_bodies_ = first;
    }
  }
  mj_kinematics(m, d);
  std::vector<Eigen::Vector2d> centres;
  for (std::size_t i = 0; i < world_colliders_.size(); ++i) {
    Collider& c = world_colliders_[i];
    if (c.geom < moving_geoms_) {
      moving_colliders_.push_back(static_cast<int>(i));
      continue;
    }
    c.extent = WorldHalfExtents(c);
    if (c.extent.head<2>().maxCoeff() > kStaticGridCell) {
      large_static_colliders_.push_back(static_cast<int>(i));  // a wall: tested every step
      continue;
    }
    static_reach_ = std::max(static_reach_, c.extent.head<2>().maxCoeff() + m->geom_margin[c.geom]);
    static_colliders_.push_back(static_cast<int>(i));
    centres.emplace_back(d->geom_xpos[3 * c.geom], d->geom_xpos[3 * c.geom + 1]);
  }
  static_grid_ = PointGrid(centres, kStaticGridCell);
  static_near_.assign(static_colliders_.size(), 0);
  // Their bits are as compiled, on, until EnableNearColliders turns off those not near.
  for (std::size_t k = 0; k < static_colliders_.size(); ++k) static_enabled_.push_back(static_cast<int>(k));
}

void World::SetColliderBits(const Collider& c, bool on) {
  model_->geom_contype[c.geom] = on ? c.contype : 0;
  model_->geom_conaffinity[c.geom] = on ? c.conaffinity : 0;
}

Eigen::Vector3d World::WorldHalfExtents(const Collider& c) const {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->geom_xmat + 9 * c.geom);
  return R.cwiseAbs() * c.half;
}

World::~World() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void World::SetObstacleTime(double t) {
  std::vector<ObstacleState> states(scenario_.obstacles.size());
  for (std::size_t i = 0; i < states.size(); ++i) states[i] = StateAt(scenario_.obstacles[i], t);
  SetObstacleStates(states, t);
}

void World::SetObstacleStates(const std::vector<ObstacleState>& states, double t) {
  data_->time = t;
  obstacle_states_ = states;
  for (std::size_t i = 0; i < obstacle_mocap_.size() && i < states.size(); ++i) {
    const int mocap = obstacle_mocap_[i];
    if (mocap < 0) continue;
    const ObstacleState& st = states[i];
    body_absent_[obstacle_body_[i]] = st.present ? 0 : 1;
    double* pos = data_->mocap_pos + 3 * mocap;
    pos[0] = st.x;
    pos[1] = st.y;
    pos[2] = st.present ? 0.0 : kParkedZ;
    double* quat = data_->mocap_quat + 4 * mocap;
    quat[0] = std::cos(0.5 * st.yaw);
    quat[1] = 0.0;
    quat[2] = 0.0;
    quat[3] = std::sin(0.5 * st.yaw);
  }
}

void World::SetRobotPose(const Eigen::Isometry3d& base, const std::vector<std::pair<std::string, double>>& joints) {
  double* q = data_->qpos + base_qpos_;
  const Eigen::Quaterniond r(base.linear());
  q[0] = base.translation().x();
  q[1] = base.translation().y();
  q[2] = base.translation().z();
  q[3] = r.w();
  q[4] = r.x();
  q[5] = r.y();
  q[6] = r.z();
  for (const auto& [name, angle] : joints) {
    const int j = mj_name2id(model_, mjOBJ_JOINT, name.c_str());
    if (j >= 0) data_->qpos[model_->jnt_qposadr[j]] = angle;
  }
}

void World::Forward() {
  {
    // The static bodies and geoms keep the poses of construction; the counts come back however
    // mj_kinematics leaves.
    struct Restore {
      mjModel* m;
      int ngeom, nbody;
      ~Restore() {
        m->ngeom = ngeom;
        m->nbody = nbody;
      }
    } restore{model_, model_->ngeom, model_->nbody};
    model_->ngeom = moving_geoms_;
    model_->nbody = moving_bodies_;
    mj_kinematics(model_, data_);
  }
  // With no world collider near, no contact is possible (when only world colliders can touch
  // the robot): MuJoCo's pass over every geom pair, which grows with the world, is skipped.
  if (EnableNearColliders() || !only_world_touches_robot_) {
    mj_collision(model_, data_);
  } else {
    data_->ncon = 0;
  }
}

bool World::EnableNearColliders() {
  if (robot_colliders_.empty()) return !world_colliders_.empty();
  // Box around the robot geoms' bounding spheres; the largest robot margin.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  double margin = 0.0;
  for (int g : robot_colliders_) {
    const Eigen::Map<const Eigen::Vector3d> c(data_->geom_xpos + 3 * g);
    lo = lo.cwiseMin(c - Eigen::Vector3d::Constant(model_->geom_rbound[g]));
    hi = hi.cwiseMax(c + Eigen::Vector3d::Constant(model_->geom_rbound[g]));
    margin = std::max(margin, model_->geom_margin[g]);
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi), robot_half = 0.5 * (hi - lo);
  // Whether a collider's world box (centre +- half extents), grown by both margins and
  // kNearPadding (rounding), overlaps the robot's box.
  auto near = [&](const Collider& c, const Eigen::Vector3d& extent) {
    const Eigen::Map<const Eigen::Vector3d> p(data_->geom_xpos + 3 * c.geom);
    const Eigen::Vector3d reach =
        robot_half + extent + Eigen::Vector3d::Constant(margin + model_->geom_margin[c.geom] + kNearPadding);
    return ((p - centre).cwiseAbs() - reach).maxCoeff() <= 0.0;
  };
  // Moving colliders (posed each step) and large static ones: tested every step.
  bool any_near = false;
  auto set_by_test = [&](const Collider& c, const Eigen::Vector3d& extent) {
    const bool on = near(c, extent);
    SetColliderBits(c, on);
    any_near = any_near || on;
  };
  for (const int i : moving_colliders_) set_by_test(world_colliders_[i], WorldHalfExtents(world_colliders_[i]));
  for (const int i : large_static_colliders_) set_by_test(world_colliders_[i], world_colliders_[i].extent);
  // The other static colliders: only those of the grid cells around the robot's box can be near;
  // of the rest, only those enabled last time have their bits on, and are turned off.
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(static_reach_ + margin + kNearPadding);
  const Eigen::Vector2d box_lo = lo.head<2>() - pad, box_hi = hi.head<2>() + pad;
  std::vector<int> enabled;
  static_grid_.ForEachInBox(box_lo, box_hi, [&](int k) {
    const Collider& c = world_colliders_[static_colliders_[k]];
    if (!near(c, c.extent)) return;
    static_near_[k] = 1;
    enabled.push_back(k);
  });
  for (const int k : static_enabled_) {
    if (!static_near_[k]) SetColliderBits(world_colliders_[static_colliders_[k]], false);
  }
  for (const int k : enabled) {
    SetColliderBits(world_colliders_[static_colliders_[k]], true);
    static_near_[k] = 0;
  }
  static_enabled_ = std::move(enabled);
  return any_near || !static_enabled_.empty();
}

bool World::BodyPresent(int body) const {
  return body < 0 || body >= static_cast<int>(body_absent_.size()) || !body_absent_[body];
}

int World::SiteId(const std::string& name) const { return mj_name2id(model_, mjOBJ_SITE, name.c_str()); }

Eigen::Isometry3d World::SitePose(int site) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const double* p = data_->site_xpos + 3 * site;
  const double* r = data_->site_xmat + 9 * site;
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  t.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r);
  return t;
}

std::vector<std::string> World::DataWarnings() const {
  std::vector<std::string> out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data_->warning[i].number > 0) out.push_back("MuJoCo data warning #" + std::to_string(i) + " raised " +
                                                    std::to_string(data_->warning[i].number) + " times");
  }
  return out;
}

}  // namespace bipednav::sim
