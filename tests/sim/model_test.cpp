// The Digit model: MJCF and URDF agree on every sensor frame (1 mm, 0.1 deg); masses, base
// height and feet on the ground match docs/architecture.md (robot and sensors).
#include <mujoco/mujoco.h>

#include <cmath>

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
