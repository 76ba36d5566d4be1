// Depth-cloud pre-processing (paper Sec. II-A): range crop, transform into the odometry frame,
// pass-through on height, fusion of the cameras' clouds and voxel-grid down-sampling.
//
// Order of operations per input cloud (cheapest first, so the voxel grid sees few points):
//   0. spatial median of far ranges in image space (depth_median_filter.hpp; clouds that carry
//      pixel indices only; an addition to the paper against far-range stereo noise);
//   1. range crop in the sensor frame: keep min_range <= |p| <= max_range (paper: 2.9 m);
//      non-finite points are dropped;
//   2. transform into the odometry frame: p_odom = base_in_odom * sensor_to_base * p;
//   3. pass-through on odometry-frame z: keep ground_min_z <= z <= max_obstacle_height (drops
//      reflections "below the floor" and everything above the robot, e.g. ceilings), and a
//      self-filter dropping points within self_filter_radius (x-y) of the base origin, where
//      only the robot's own legs can be;
// then all clouds are concatenated (fusion) and one pcl::VoxelGrid with a cubic leaf of
// voxel_leaf_size replaces the points of each occupied voxel by their centroid.
//
// Frames: input points in each DepthCloud's sensor frame (nav/common/sensor_data.hpp); output in
// the odometry frame. `base_in_odom` is the robot base (pelvis) pose in the odometry frame.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <vector>

#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "nav/perception/depth_median_filter.hpp"
#include "nav/perception/point_types.hpp"

namespace bipednav::perception {

struct CloudFilterConfig {
  double voxel_leaf_size = 0.05;      // m, voxel edge; 0 disables the voxel grid (else >= 0.005)
  double min_range = 0.0;             // m, from the sensor origin
  double max_range = 2.9;             // m, from the sensor origin (paper: 2.9 m)
  double ground_min_z = -0.10;        // m, odom frame: lower points are dropped (reflections)
  double max_obstacle_height = 1.8;   // m, odom frame: higher points are dropped (above the robot)
  double self_filter_radius = 0.25;   // m, x-y distance from the base origin; 0 disables
  DepthMedianConfig median;           // step 0; median.window = 1 disables it
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const CloudFilterConfig& config);

/// Point counts of one Filter() call; the paper's "average size reduction" is Reduction().
struct FilterStats {
  std::size_t points_in = 0;          // all points of all input clouds
  std::size_t points_after_crop = 0;  // after range crop and pass-through
  std::size_t points_out = 0;         // after the voxel grid
  /// 1 - points_out / points_in, in [0, 1]; 0 for an empty input.
  double Reduction() const {
    return points_in == 0 ? 0.0 : 1.0 - static_cast<double>(points_out) / static_cast<double>(points_in);
  }
};

struct FilteredCloud {
  PointList points;                          // odometry frame, m
  std::vector<Eigen::Vector3f> sensor_origins;  // each input sensor's origin, odometry frame
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // mean of sensor_origins (ray-tracing origin)
  FilterStats stats;
};

/// Keeps scratch buffers between calls (no per-frame allocation churn): use one instance per
/// thread.
class CloudFilter {
 public:
  /// Validates: 0 <= min_range < max_range, ground_min_z < max_obstacle_height, self_filter_radius >= 0,
  /// voxel_leaf_size == 0 or >= 0.005, and the median's config (DepthMedianFilter::Create).
  static Result<CloudFilter> Create(const CloudFilterConfig& config);
  ~CloudFilter();
  CloudFilter(CloudFilter&&) noexcept;
  CloudFilter& operator=(CloudFilter&&) noexcept;

  /// Filters and fuses any number of depth clouds taken at the same base pose.
  FilteredCloud Filter(const std::vector<const DepthCloud*>& clouds, const Eigen::Isometry3d& base_in_odom);
  FilteredCloud Filter(const std::vector<DepthCloud>& clouds, const Eigen::Isometry3d& base_in_odom);

  /// Steps 1-3 (no median) for one cloud, appending the surviving odometry-frame points to `out`.
  /// Returns the sensor origin in the odometry frame.
  Eigen::Vector3f CropAndTransform(const DepthCloud& cloud, const Eigen::Isometry3d& base_in_odom,
                                   PointList* out) const;

  /// pcl::VoxelGrid (centroid of each occupied voxel) with the configured leaf size.
  PointList VoxelCentroids(const PointList& points);

  const CloudFilterConfig& config() const { return config_; }

 private:
  struct Scratch;  // PCL clouds reused between calls (keeps PCL out of this header)
  CloudFilter(const CloudFilterConfig& config, DepthMedianFilter median);
  Eigen::Vector3f CropAndTransformPoints(const std::vector<Eigen::Vector3f>& points,
                                         const Eigen::Isometry3d& sensor_to_base,
                                         const Eigen::Isometry3d& base_in_odom, PointList* out) const;
  CloudFilterConfig config_;
  DepthMedianFilter median_;
  std::unique_ptr<Scratch> scratch_;
  PointList fused_;
};

}  // namespace bipednav::perception
