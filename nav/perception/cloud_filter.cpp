#include "nav/perception/cloud_filter.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <string>

namespace bipednav::perception {

struct CloudFilter::Scratch {
  pcl::PointCloud<pcl::PointXYZ>::Ptr input{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ> output;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
};

CloudFilter::CloudFilter(const CloudFilterConfig& config, DepthMedianFilter median)
    : config_(config), median_(std::move(median)), scratch_(std::make_unique<Scratch>()) {
  const float leaf = static_cast<float>(config_.voxel_leaf_size);
  if (leaf > 0.0f) scratch_->grid.setLeafSize(leaf, leaf, leaf);
}
CloudFilter::~CloudFilter() = default;
CloudFilter::CloudFilter(CloudFilter&&) noexcept = default;
CloudFilter& CloudFilter::operator=(CloudFilter&&) noexcept = default;

Result<void> Validate(const CloudFilterConfig& c) {
  if (!(c.min_range >= 0.0) || !(c.max_range > c.min_range)) {
    return MakeError("CloudFilterConfig: need 0 <= min_range < max_range (got min_range=" +
                     std::to_string(c.min_range) + ", max_range=" + std::to_string(c.max_range) + ")");
  }
  if (!(c.max_obstacle_height > c.ground_min_z)) {
    return MakeError("CloudFilterConfig: need ground_min_z < max_obstacle_height");
  }
  if (!(c.self_filter_radius >= 0.0)) return MakeError("CloudFilterConfig: self_filter_radius must be >= 0");
  if (!(c.voxel_leaf_size == 0.0 || c.voxel_leaf_size >= 0.005)) {
    return MakeError("CloudFilterConfig: voxel_leaf_size must be 0 (off) or >= 0.005 m");
  }
  return {};
}

Result<CloudFilter> CloudFilter::Create(const CloudFilterConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  auto median = DepthMedianFilter::Create(c.median);
  if (!median) return MakeError("CloudFilterConfig.median: " + median.error());
  return CloudFilter(c, std::move(median.value()));
}

Eigen::Vector3f CloudFilter::CropAndTransform(const DepthCloud& cloud, const Eigen::Isometry3d& base_in_odom,
                                              PointList* out) const {
  return CropAndTransformPoints(cloud.points, cloud.sensor_to_base, base_in_odom, out);
}

Eigen::Vector3f CloudFilter::CropAndTransformPoints(const std::vector<Eigen::Vector3f>& points,
                                                    const Eigen::Isometry3d& sensor_to_base,
                                                    const Eigen::Isometry3d& base_in_odom, PointList* out) const {
  const Eigen::Isometry3f t = (base_in_odom * sensor_to_base).cast<float>();
  const Eigen::Matrix3f r = t.linear();
  const Eigen::Vector3f o = t.translation();
  const float min_r2 = static_cast<float>(config_.min_range * config_.min_range);
  const float max_r2 = static_cast<float>(config_.max_range * config_.max_range);
  const float z_lo = static_cast<float>(config_.ground_min_z);
  const float z_hi = static_cast<float>(config_.max_obstacle_height);
  const float bx = static_cast<float>(base_in_odom.translation().x());
  const float by = static_cast<float>(base_in_odom.translation().y());
  const float self_r2 = static_cast<float>(config_.self_filter_radius * config_.self_filter_radius);
  out->reserve(out->size() + points.size());
  for (const Eigen::Vector3f& p : points) {
    const float r2 = p.squaredNorm();
    if (!(r2 >= min_r2 && r2 <= max_r2)) continue;  // also drops NaN
    const Eigen::Vector3f q = r * p + o;
    if (q.z() < z_lo || q.z() > z_hi) continue;
    const float sx = q.x() - bx;
    const float sy = q.y() - by;
    if (sx * sx + sy * sy < self_r2) continue;
    out->push_back(q);
  }
  return o;
}

PointList CloudFilter::VoxelCentroids(const PointList& points) {
  if (config_.voxel_leaf_size == 0.0 || points.empty()) return points;
  pcl::PointCloud<pcl::PointXYZ>& in = *scratch_->input;
  in.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    in[k].x = points[k].x();
    in[k].y = points[k].y();
    in[k].z = points[k].z();
  }
  scratch_->grid.setInputCloud(scratch_->input);
  scratch_->grid.filter(scratch_->output);
  PointList result;
  result.reserve(scratch_->output.size());
  for (const pcl::PointXYZ& p : scratch_->output) result.emplace_back(p.x, p.y, p.z);
  return result;
}

FilteredCloud CloudFilter::Filter(const std::vector<const DepthCloud*>& clouds,
                                  const Eigen::Isometry3d& base_in_odom) {
  FilteredCloud result;
  PointList& fused = fused_;
  fused.clear();
  for (const DepthCloud* cloud : clouds) {
    if (cloud == nullptr) continue;
    result.stats.points_in += cloud->points.size();
    const std::vector<Eigen::Vector3f>& points = median_.Apply(*cloud);
    result.sensor_origins.push_back(CropAndTransformPoints(points, cloud->sensor_to_base, base_in_odom, &fused));
  }
  result.stats.points_after_crop = fused.size();
  result.points = VoxelCentroids(fused);
  result.stats.points_out = result.points.size();
  if (!result.sensor_origins.empty()) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& o : result.sensor_origins) sum += o;
    result.origin = sum / static_cast<float>(result.sensor_origins.size());
  } else {
    result.origin = base_in_odom.translation().cast<float>();
  }
  return result;
}

FilteredCloud CloudFilter::Filter(const std::vector<DepthCloud>& clouds, const Eigen::Isometry3d& base_in_odom) {
  std::vector<const DepthCloud*> ptrs;
  ptrs.reserve(clouds.size());
  for (const DepthCloud& c : clouds) ptrs.push_back(&c);
  return Filter(ptrs, base_in_odom);
}

}  // namespace bipednav::perception
