// The Digit model: MJCF and URDF agree on every sensor frame (1 mm, 0.1 deg) and on every visual
// shape (scripts/digit-visuals.py writes both); masses, base height and feet on the ground match
// the facts in the model's header; the visual geoms are massless, collide with nothing and stay
// out of the sensors' ray group.
#include <mujoco/mujoco.h>

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>

#include "sim/core/simulation.hpp"
#include "sim/robot/urdf_robot_description.hpp"
#include "sim_test_util.hpp"

namespace bipednav::sim {
namespace {

using testing::kModelPath;
using testing::kUrdfPath;

class ModelTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    char err[512] = {0};
    model_ = mj_loadXML(kModelPath, nullptr, err, sizeof(err));
    ASSERT_NE(model_, nullptr) << err;
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);
  }
  void TearDown() override {
    mj_deleteData(data_);
    mj_deleteModel(model_);
    MujocoTest::TearDown();
  }
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

TEST_F(ModelTest, SensorFramesAgreeWithUrdf) {
  for (const char* name : {"depth_front", "depth_rear", "lidar"}) {
    const int site = mj_name2id(model_, mjOBJ_SITE, name);
    ASSERT_GE(site, 0) << name;
    const Eigen::Isometry3d mjcf = SiteInBase(model_, site);
    auto urdf = LinkPoseInBase(kUrdfPath, name);
    ASSERT_TRUE(urdf.ok()) << urdf.error();
    EXPECT_LT((mjcf.translation() - urdf->translation()).norm(), 1e-3) << name;
    const double angle = Eigen::AngleAxisd(mjcf.linear().transpose() * urdf->linear()).angle();
    EXPECT_LT(angle, 0.1 * M_PI / 180.0) << name;
  }
}

TEST_F(ModelTest, SensorMountsMatchDatasheetFacts) {
  auto d = LoadRobotDescription(kUrdfPath);
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_NEAR(d->depth_front_in_base.translation().x(), 0.062, 1e-9);
  // Front camera looks forward and 45 deg down; rear camera backward and 45 deg down.
  const Eigen::Vector3d front = d->depth_front_in_base.linear().col(0);
  const Eigen::Vector3d rear = d->depth_rear_in_base.linear().col(0);
  EXPECT_NEAR(front.x(), std::cos(M_PI / 4), 1e-6);
  EXPECT_NEAR(front.z(), -std::sin(M_PI / 4), 1e-6);
  EXPECT_NEAR(rear.x(), -std::cos(M_PI / 4), 1e-6);
  EXPECT_NEAR(rear.z(), -std::sin(M_PI / 4), 1e-6);
  EXPECT_NEAR(d->lidar_in_base.translation().z(), 0.475, 1e-9);
  EXPECT_NEAR(d->base_height, 1.0, 1e-9);
  EXPECT_GT(d->footprint_radius, 0.2);
}

TEST_F(ModelTest, MassBaseHeightAndFeet) {
  double mass = 0.0;
  for (int b = 0; b < model_->nbody; ++b) mass += model_->body_mass[b];
  EXPECT_NEAR(mass, 48.0, 1.0);
  const int base = mj_name2id(model_, mjOBJ_BODY, "base");
  EXPECT_NEAR(data_->xpos[3 * base + 2], 1.0, 1e-9);
  for (const char* foot : {"left_foot", "right_foot"}) {
    const int g = mj_name2id(model_, mjOBJ_GEOM, foot);
    ASSERT_GE(g, 0);
    const double bottom = data_->geom_xpos[3 * g + 2] - model_->geom_size[3 * g + 2];
    EXPECT_NEAR(bottom, 0.0, 0.01) << foot;
  }
}

TEST_F(ModelTest, VisualShapesAgreeWithUrdfAndStayOutOfEverythingButTheRenderer) {
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(kUrdfPath);
  ASSERT_TRUE(urdf != nullptr);
  std::map<int, int> seen_per_body;  // MJCF body -> visual geoms matched so far (in file order)
  int visuals = 0;
  for (int g = 0; g < model_->ngeom; ++g) {
    if (model_->geom_group[g] != 2 || mj_id2name(model_, mjOBJ_GEOM, g) != nullptr) continue;  // named: sensor housings
    ++visuals;
    EXPECT_EQ(model_->geom_contype[g], 0);
    EXPECT_EQ(model_->geom_conaffinity[g], 0);
    const int body = model_->geom_bodyid[g];
    const char* name = mj_id2name(model_, mjOBJ_BODY, body);
    urdf::LinkConstSharedPtr link = urdf->getLink(name);
    ASSERT_TRUE(link != nullptr) << name;
    const int k = seen_per_body[body]++;
    ASSERT_LT(k, static_cast<int>(link->visual_array.size())) << name << ": the URDF has fewer visuals";
    const urdf::Visual& v = *link->visual_array[static_cast<std::size_t>(k)];
    const urdf::Pose& o = v.origin;
    const Eigen::Vector3d urdf_pos(o.position.x, o.position.y, o.position.z);
    const Eigen::Quaterniond urdf_rot(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z);
    const mjtNum* p = model_->geom_pos + 3 * g;
    const mjtNum* q = model_->geom_quat + 4 * g;
    const mjtNum* size = model_->geom_size + 3 * g;
    EXPECT_LT((Eigen::Vector3d(p[0], p[1], p[2]) - urdf_pos).norm(), 1e-3) << name << " visual " << k;
    Eigen::Vector3d expected_size;
    switch (model_->geom_type[g]) {
      case mjGEOM_BOX: {
        ASSERT_EQ(v.geometry->type, urdf::Geometry::BOX) << name << " visual " << k;
        const auto& b = static_cast<const urdf::Box&>(*v.geometry).dim;
        expected_size = Eigen::Vector3d(b.x / 2, b.y / 2, b.z / 2);
        break;
      }
      case mjGEOM_CYLINDER: {
        ASSERT_EQ(v.geometry->type, urdf::Geometry::CYLINDER) << name << " visual " << k;
        const auto& c = static_cast<const urdf::Cylinder&>(*v.geometry);
        expected_size = Eigen::Vector3d(c.radius, c.length / 2, size[2]);
        break;
      }
      case mjGEOM_SPHERE:
        ASSERT_EQ(v.geometry->type, urdf::Geometry::SPHERE) << name << " visual " << k;
        expected_size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*v.geometry).radius, size[1], size[2]);
        break;
      default:
        ADD_FAILURE() << name << " visual " << k << ": only boxes, cylinders and spheres (URDF has no other)";
        continue;
    }
    EXPECT_LT((Eigen::Vector3d(size[0], size[1], size[2]) - expected_size).norm(), 1e-3) << name << " visual " << k;
    if (model_->geom_type[g] != mjGEOM_SPHERE) {
      const Eigen::Quaterniond mj_rot(q[0], q[1], q[2], q[3]);
      EXPECT_LT(mj_rot.angularDistance(urdf_rot), 0.1 * M_PI / 180.0) << name << " visual " << k;
    }
  }
  EXPECT_GT(visuals, 50);
  for (const auto& [body, count] : seen_per_body) {
    EXPECT_EQ(count, static_cast<int>(urdf->getLink(mj_id2name(model_, mjOBJ_BODY, body))->visual_array.size()))
        << mj_id2name(model_, mjOBJ_BODY, body) << ": the URDF has more visuals";
  }
}

TEST_F(ModelTest, KinematicTreeHasDigitJoints) {
  for (const char* side : {"left_", "right_"}) {
    for (const char* j : {"hip_roll", "hip_yaw", "hip_pitch", "knee", "shin", "tarsus", "toe_pitch", "toe_roll",
                          "shoulder_roll", "shoulder_pitch", "shoulder_yaw", "elbow"}) {
      EXPECT_GE(mj_name2id(model_, mjOBJ_JOINT, (std::string(side) + j).c_str()), 0) << side << j;
    }
  }
  // Only primitive geoms (sensors must never walk mesh triangles).
  for (int g = 0; g < model_->ngeom; ++g) EXPECT_NE(model_->geom_type[g], mjGEOM_MESH);
}

}  // namespace
}  // namespace bipednav::sim
