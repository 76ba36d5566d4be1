#include "nav/odometry/lidar_odometry.hpp"

#include <cmath>

#include "nav/odometry/deskew.hpp"
#include "nav/odometry/so3.hpp"
#include "nav/odometry/voxel_filter.hpp"

namespace bipednav::odometry {

Result<void> Validate(const LidarOdometryConfig& c) {
  if (auto ok = Validate(c.features); !ok) return ok;
  if (auto ok = Validate(c.map); !ok) return ok;
  if (auto ok = Validate(c.registration); !ok) return MakeError("LidarOdometryConfig.registration: " + ok.error());
  const CorrespondenceConfig& m = c.matching;
  if (!(m.max_distance > 0.0) || m.knn < 3 || !(m.line_eigen_ratio > 1.0) || !(m.plane_fit_tolerance > 0.0) ||
      !(m.min_plane_spread >= 0.0))
    return MakeError("LidarOdometryConfig: bad correspondence parameters (need knn >= 3)");
  if (!(c.mapping_edge_voxel >= 0.0) || !(c.mapping_plane_voxel >= 0.0))
    return MakeError("LidarOdometryConfig: mapping voxels must be >= 0");
  if (!(c.residual_stddev > 0.0)) return MakeError("LidarOdometryConfig: residual_stddev must be > 0");
  return {};
}

Result<LidarOdometry> LidarOdometry::Create(const LidarOdometryConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  auto fe = FeatureExtractor::Create(c.features);
  if (!fe) return MakeError(fe.error());
  auto map = FeatureMap::Create(c.map);
  if (!map) return MakeError(map.error());
  return LidarOdometry(c, std::move(fe.value()), std::move(map.value()));
}

ScanMatch LidarOdometry::Match(const LidarSweep& sweep, const MotionPrior& prior) {
  ScanMatch out;
  const double period = sweep.period > 0.0 ? sweep.period : 0.1;
  out.stamp = sweep.stamp + period;
  out.base_in_odom = prior.base_in_odom;
  sensor_to_base_ = sweep.sensor_to_base;
  const Eigen::Isometry3d& S = sensor_to_base_;

  FeatureSet raw = extractor_.Extract(sweep, pool_.get());
  out.sharp = static_cast<int>(raw.sharp.size());
  out.flat = static_cast<int>(raw.flat.size());
  out.less_sharp = static_cast<int>(raw.less_sharp.size());
  out.less_flat = static_cast<int>(raw.less_flat.size());
  const Eigen::Isometry3d lidar_motion = config_.deskew ? S.inverse() * prior.base_motion * S : Eigen::Isometry3d::Identity();
  // Three independent pieces, side by side on the pool (each writes only its own result): the
  // whole sweep's range image for carving, and the de-skewed, voxelised edges and planes.
  pending_image_.reset();
  const auto carve_image = [&] {
    if (!config_.map.carve) return;
    std::vector<std::uint16_t> rings;
    rings.reserve(sweep.points.size());
    for (const LidarPoint& p : sweep.points) rings.push_back(p.ring);
    pending_image_.emplace(DeskewSweepToEnd(sweep, lidar_motion), rings, sweep.num_rings, config_.map.carve_azimuth_bins,
                           config_.map.carve_elevation_tolerance);
  };
  const auto edges = [&] {
    if (config_.deskew) DeskewToEnd(lidar_motion, period, &raw.less_sharp);
    pending_edges_ = VoxelNearestToCentroid(raw.less_sharp, static_cast<float>(config_.mapping_edge_voxel));
  };
  const auto planes = [&] {
    if (config_.deskew) DeskewToEnd(lidar_motion, period, &raw.less_flat);
    pending_planes_ = VoxelNearestToCentroid(raw.less_flat, static_cast<float>(config_.mapping_plane_voxel));
  };
  pool_->RunTasks({carve_image, planes, edges});
  pending_ground_z_ = prior.ground_z;
  pending_stamp_ = out.stamp;
  pending_ = true;
  out.map_edges = map_.edges().cloud.size();
  out.map_planes = map_.planes().cloud.size();
  if (map_.empty()) {  // (no mature points yet)
    out.localizability = FewFeatures(0, config_.registration.localizability);
    out.localizability.reason = "no map yet";
    return out;
  }

  const auto find = [&](const Eigen::Isometry3d& T, RegistrationProblem* p) {
    FindScanToMap(pending_edges_, pending_planes_, map_.edges(), map_.planes(), T, config_.matching, p, pool_.get());
  };
  const RegistrationResult r = Register(find, prior.base_in_odom * S, Eigen::Vector3d::UnitZ(), config_.registration);
  out.lines = r.lines;
  out.planes = r.planes;
  out.localizability = r.localizability;
  if (r.lines + r.planes < config_.registration.localizability.min_correspondences) return out;
  out.registered = true;
  out.base_in_odom = r.transform * S.inverse();
  out.planar_information = BasePlanarInformation(r.localizability, r.transform);
  const Eigen::Vector3d h1 = r.transform.linear() * r.localizability.h1;
  out.weak_directions = DescribeWeakDirections(r.localizability, std::atan2(h1.y(), h1.x()));
  out.localizability.reason = out.weak_directions;
  return out;
}

Eigen::Matrix3d LidarOdometry::BasePlanarInformation(const Localizability& l, const Eigen::Isometry3d& lidar_in_odom) const {
  // y = [t.h1, t.h2, L dpsi] of the LiDAR from e = [dx, dy, dpsi] of the base (odometry frame):
  // the LiDAR moves by d_base - dpsi * (z x r), r = base - LiDAR (horizontal), under a rotation
  // dpsi about the LiDAR's vertical axis.
  const Eigen::Vector3d h1 = lidar_in_odom.linear() * l.h1, h2 = lidar_in_odom.linear() * l.h2;
  Eigen::Vector3d r = lidar_in_odom.linear() * sensor_to_base_.inverse().translation();
  r.z() = 0.0;
  const Eigen::Vector3d zr = Eigen::Vector3d::UnitZ().cross(r);
  Eigen::Matrix3d M;
  M << h1.x(), h1.y(), -h1.dot(zr),  //
      h2.x(), h2.y(), -h2.dot(zr),   //
      0.0, 0.0, config_.registration.localizability.rotation_length_scale;
  return M.transpose() * l.planar_information * M / (config_.residual_stddev * config_.residual_stddev);
}

std::size_t LidarOdometry::Insert(const Eigen::Isometry3d& base_in_odom) {
  if (!pending_) return 0;
  const Eigen::Isometry3d T = base_in_odom * sensor_to_base_;
  TransformCloud(T, &pending_edges_);
  TransformCloud(T, &pending_planes_);
  std::size_t carved = 0;
  if (pending_image_) {
    const Carving carving{*pending_image_, T, pending_ground_z_};
    carved = map_.Insert(pending_edges_, pending_planes_, T.translation(), pending_stamp_, &carving, pool_.get());
  } else {
    map_.Insert(pending_edges_, pending_planes_, T.translation(), pending_stamp_);
  }
  pending_edges_.clear();
  pending_planes_.clear();
  pending_image_.reset();
  pending_ = false;
  return carved;
}

ScanMatch LidarOdometry::Process(const LidarSweep& sweep) {
  const double period = sweep.period > 0.0 ? sweep.period : 0.1;
  const double end = sweep.stamp + period;
  MotionPrior prior;
  prior.base_in_odom = config_.initial_base_in_odom;
  if (last_pose_ && previous_pose_ && last_stamp_ - previous_stamp_ > 1e-6) {
    // Constant velocity: the last inter-sweep motion rescaled to this interval and to the sweep.
    const Eigen::Isometry3d delta = previous_pose_->inverse() * *last_pose_;
    const double dt = last_stamp_ - previous_stamp_;
    prior.base_in_odom = *last_pose_ * ScaleMotion(delta, (end - last_stamp_) / dt);
    prior.base_motion = ScaleMotion(delta, period / dt);
  } else if (last_pose_) {
    prior.base_in_odom = *last_pose_;
  }
  // (The first sweep's motion is unknown: the map starts with it skewed, as LOAM's origin sweep.)
  ScanMatch m = Match(sweep, prior);
  Insert(m.base_in_odom);
  previous_pose_ = last_pose_;
  previous_stamp_ = last_stamp_;
  last_pose_ = m.base_in_odom;
  last_stamp_ = end;
  return m;
}

}  // namespace bipednav::odometry
