#include "nav/odometry/lidar_odometry.hpp"

#include "nav/odometry/deskew.hpp"
#include "nav/odometry/so3.hpp"
#include "nav/odometry/voxel_filter.hpp"

namespace bipednav::odometry {
namespace {

// True when `a` and `b` differ by more than the given translation (m) or rotation (rad).
bool FarApart(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double translation, double rotation) {
  const Eigen::Isometry3d d = a.inverse() * b;
  return d.translation().norm() > translation || LogSO3(d.linear()).norm() > rotation;
}

// `m` with its translation and rotation vector shortened to at most the given norms.
Eigen::Isometry3d ClampMotion(const Eigen::Isometry3d& m, double translation, double rotation) {
  Eigen::Vector3d t = m.translation();
  Eigen::Vector3d phi = LogSO3(m.linear());
  if (t.norm() > translation) t *= translation / t.norm();
  if (phi.norm() > rotation) phi *= rotation / phi.norm();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = ExpSO3(phi);
  out.translation() = t;
  return out;
}

}  // namespace

Result<LidarOdometry> LidarOdometry::Create(const LidarOdometryConfig& c) {
  auto fe = FeatureExtractor::Create(c.features);
  if (!fe) return MakeError(fe.error());
  auto map = LocalMap::Create(c.map);
  if (!map) return MakeError(map.error());
  for (const auto* r : {&c.scan_to_scan, &c.scan_to_map}) {
    auto ok = ValidateRegistrationConfig(*r, r == &c.scan_to_scan ? "LidarOdometryConfig.scan_to_scan"
                                                                  : "LidarOdometryConfig.scan_to_map");
    if (!ok) return MakeError(ok.error());
  }
  for (const auto* m : {&c.scan_to_scan_matching, &c.scan_to_map_matching}) {
    if (!(m->max_distance > 0.0) || m->knn < 3 || m->max_ring_offset < 1 || !(m->line_eigen_ratio > 1.0) ||
        !(m->plane_fit_tolerance > 0.0) || !(m->min_plane_spread >= 0.0))
      return MakeError("LidarOdometryConfig: bad correspondence parameters (need knn >= 3)");
  }
  if (c.mapping_interval < 1) return MakeError("LidarOdometryConfig: mapping_interval must be >= 1");
  if (!(c.max_motion_deviation > 0.0) || !(c.max_motion_deviation_rotation > 0.0) ||
      !(c.max_mapping_correction > 0.0) || !(c.max_mapping_correction_rotation > 0.0) ||
      !(c.motion_model_max_correction >= 0.0) || !(c.motion_model_max_correction_rotation >= 0.0))
    return MakeError("LidarOdometryConfig: plausibility gates must be > 0");
  if (!(c.mapping_edge_voxel >= 0.0) || !(c.mapping_plane_voxel >= 0.0))
    return MakeError("LidarOdometryConfig: mapping voxels must be >= 0");
  return LidarOdometry(c, std::move(fe.value()), std::move(map.value()));
}

OdometryEstimate LidarOdometry::Process(const LidarSweep& sweep) {
  SweepFeatures s = ExtractFeatures(sweep);
  Odometry(&s);
  return Mapping(&s);
}

SweepFeatures LidarOdometry::ExtractFeatures(const LidarSweep& sweep) const {
  SweepFeatures s;
  s.stamp = sweep.stamp;
  s.period = sweep.period > 0.0 ? sweep.period : 0.1;
  s.num_rings = sweep.num_rings;
  s.sensor_to_base = sweep.sensor_to_base;
  s.raw = extractor_.Extract(sweep);
  return s;
}

void LidarOdometry::Deskew(const Eigen::Isometry3d& motion, SweepFeatures* s) const {
  s->deskewed = s->raw;
  if (!config_.deskew) return;
  for (FeatureCloud* c : {&s->deskewed.sharp, &s->deskewed.less_sharp, &s->deskewed.flat, &s->deskewed.less_flat})
    DeskewToEnd(motion, s->period, c);
}

Eigen::Isometry3d LidarOdometry::RegisterToPrevious(const SweepFeatures& s, const Eigen::Isometry3d& initial,
                                                    Degeneracy* degeneracy) const {
  const auto find = [&](const Eigen::Isometry3d& T, RegistrationProblem* p) {
    FindScanToScan(s.deskewed.sharp, s.deskewed.flat, prev_edges_, prev_planes_, T, config_.scan_to_scan_matching, p);
  };
  const RegistrationResult r = Register(find, initial, config_.scan_to_scan);
  *degeneracy = r.degeneracy;
  return r.transform;
}

void LidarOdometry::Odometry(SweepFeatures* s) {
  if (!initialized_) {
    Deskew(Eigen::Isometry3d::Identity(), s);
    return;
  }
  const double dt = s->stamp - last_stamp_ > 1e-6 ? s->stamp - last_stamp_ : s->period;
  // Constant velocity: the last motion rescaled to this interval and to the sweep's duration.
  const Eigen::Isometry3d predicted = ScaleMotion(last_motion_, dt / last_dt_);
  Deskew(ScaleMotion(last_motion_, s->period / last_dt_), s);
  s->motion = RegisterToPrevious(*s, predicted, &s->odometry_degeneracy);
  // (Not on the second sweep: the first one could not be de-skewed, and registering a
  // de-skewed sweep to a skewed one would bias the motion.)
  if (config_.deskew && config_.redeskew && sweep_count_ >= 2) {
    Deskew(ScaleMotion(s->motion, s->period / dt), s);
    s->motion = RegisterToPrevious(*s, s->motion, &s->odometry_degeneracy);
  }
  // (From the third sweep on: the second one's prediction is the unknown identity.)
  if (sweep_count_ >= 2 && FarApart(predicted, s->motion, config_.max_motion_deviation,
                                    config_.max_motion_deviation_rotation)) {
    s->motion = predicted;
    s->rejected_motion = true;
  }
  Deskew(ScaleMotion(s->motion, s->period / dt), s);
}

OdometryEstimate LidarOdometry::Mapping(SweepFeatures* s) {
  OdometryEstimate out;
  const double dt = initialized_ && s->stamp - last_stamp_ > 1e-6 ? s->stamp - last_stamp_ : s->period;
  Eigen::Isometry3d pose = initialized_ ? pose_ * s->motion : Eigen::Isometry3d::Identity();
  out.odometry_degeneracy = s->odometry_degeneracy;
  out.degeneracy = s->odometry_degeneracy;
  const FeatureCloud edges = VoxelDownsample(s->deskewed.less_sharp, static_cast<float>(config_.mapping_edge_voxel));
  const FeatureCloud planes = VoxelDownsample(s->deskewed.less_flat, static_cast<float>(config_.mapping_plane_voxel));
  // The first sweep cannot be de-skewed (its motion is unknown), so the map starts with the
  // second one; scan-to-map then runs on every mapping_interval-th sweep after it.
  const bool map_now = sweep_count_ >= 1 && (sweep_count_ - 1) % config_.mapping_interval == 0;
  if (initialized_ && map_now && !map_.empty()) {
    const auto find = [&](const Eigen::Isometry3d& T, RegistrationProblem* p) {
      FindScanToMap(edges, planes, map_.edges(), map_.planes(), T, config_.scan_to_map_matching, p);
    };
    const RegistrationResult r = Register(find, pose, config_.scan_to_map);
    // (Never twice in a row, so a genuine drift larger than the gate cannot lock mapping out.)
    if (last_mapping_accepted_ &&
        FarApart(pose, r.transform, config_.max_mapping_correction, config_.max_mapping_correction_rotation)) {
      out.rejected_mapping = true;
      last_mapping_accepted_ = false;
    } else {
      last_mapping_accepted_ = true;
      pose = r.transform;
      out.degeneracy = r.degeneracy;
      out.mapped = true;
    }
  }
  out.rejected_motion = s->rejected_motion;
  if (map_now && !out.rejected_mapping) {
    FeatureCloud e = edges, p = planes;
    TransformCloud(pose, &e);
    TransformCloud(pose, &p);
    map_.Insert(e, p, pose.translation());
  }
  if (!initialized_) sensor_to_base_ = s->sensor_to_base;
  out.sweep_motion = initialized_ ? pose_.inverse() * pose : Eigen::Isometry3d::Identity();
  if (initialized_) {
    // A scan-to-map correction mostly removes drift accumulated over several sweeps; only a
    // bounded share of it enters the motion model (replayed whole, a bad fix fed back).
    const Eigen::Isometry3d correction = s->motion.inverse() * out.sweep_motion;
    last_motion_ = FarApart(Eigen::Isometry3d::Identity(), correction, config_.motion_model_max_correction,
                            config_.motion_model_max_correction_rotation)
                       ? s->motion * ClampMotion(correction, config_.motion_model_max_correction,
                                                 config_.motion_model_max_correction_rotation)
                       : out.sweep_motion;
    last_dt_ = dt;
  }
  pose_ = pose;
  last_stamp_ = s->stamp;
  initialized_ = true;
  ++sweep_count_;
  prev_edges_.Build(s->deskewed.less_sharp, s->num_rings);
  prev_planes_.Build(s->deskewed.less_flat, s->num_rings);

  out.stamp = s->stamp + s->period;
  out.lidar_in_origin = pose_;
  out.base_in_odom = config_.initial_base_in_odom * sensor_to_base_ * pose_ * sensor_to_base_.inverse();
  out.pose2d = Pose2D{out.base_in_odom.translation().x(), out.base_in_odom.translation().y(),
                      YawOf(out.base_in_odom.linear())};
  out.sharp = static_cast<int>(s->raw.sharp.size());
  out.flat = static_cast<int>(s->raw.flat.size());
  out.less_sharp = static_cast<int>(s->raw.less_sharp.size());
  out.less_flat = static_cast<int>(s->raw.less_flat.size());
  out.map_edges = map_.edges().cloud.size();
  out.map_planes = map_.planes().cloud.size();
  return out;
}

}  // namespace bipednav::odometry
