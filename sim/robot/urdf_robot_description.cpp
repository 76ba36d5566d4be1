#include "sim/robot/urdf_robot_description.hpp"

#include <urdf_parser/urdf_parser.h>

#include <cmath>

namespace bipednav::sim {
namespace {

Eigen::Isometry3d ToIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

Result<urdf::ModelInterfaceSharedPtr> Parse(const std::string& path) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) return MakeError(path + ": not a readable URDF file");
  if (!model->getLink("base")) return MakeError(path + ": URDF has no link named 'base'");
  return model;
}

Result<Eigen::Isometry3d> PoseInBase(const urdf::ModelInterface& model, const std::string& path,
                                     const std::string& name) {
  urdf::LinkConstSharedPtr link = model.getLink(name);
  if (!link) return MakeError(path + ": URDF has no link named '" + name + "'");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  while (link && link->name != "base") {
    if (!link->parent_joint) return MakeError(path + ": link '" + name + "' is not below 'base'");
    pose = ToIsometry(link->parent_joint->parent_to_joint_origin_transform) * pose;
    link = model.getLink(link->parent_joint->parent_link_name);
  }
  if (!link) return MakeError(path + ": link '" + name + "' is not below 'base'");
  return pose;
}

}  // namespace

Result<Eigen::Isometry3d> LinkPoseInBase(const std::string& urdf_path, const std::string& link) {
  auto model = Parse(urdf_path);
  if (!model) return MakeError(model.error());
  return PoseInBase(**model, urdf_path, link);
}

Result<RobotDescription> LoadRobotDescription(const std::string& urdf_path) {
  auto model = Parse(urdf_path);
  if (!model) return MakeError(model.error());
  RobotDescription d;
  struct Mount { const char* link; Eigen::Isometry3d* out; };
  for (const Mount& m : {Mount{"depth_front", &d.depth_front_in_base}, Mount{"depth_rear", &d.depth_rear_in_base},
                         Mount{"lidar", &d.lidar_in_base}}) {
    auto pose = PoseInBase(**model, urdf_path, m.link);
    if (!pose) return MakeError(pose.error());
    *m.out = *pose;
  }
  auto footprint_pose = PoseInBase(**model, urdf_path, "base_footprint");
  if (!footprint_pose) return MakeError(footprint_pose.error());
  d.base_height = -footprint_pose->translation().z();
  urdf::LinkConstSharedPtr footprint = (*model)->getLink("base_footprint");
  if (!footprint->collision || !footprint->collision->geometry ||
      footprint->collision->geometry->type != urdf::Geometry::CYLINDER) {
    return MakeError(urdf_path + ": link 'base_footprint' needs a collision cylinder (the footprint)");
  }
  d.footprint_radius = static_cast<const urdf::Cylinder&>(*footprint->collision->geometry).radius;
  if (!(d.footprint_radius > 0.0) || !(d.base_height > 0.0)) {
    return MakeError(urdf_path + ": footprint radius and base height must be positive");
  }
  return d;
}

}  // namespace bipednav::sim
