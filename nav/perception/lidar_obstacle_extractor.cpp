#include "nav/perception/lidar_obstacle_extractor.hpp"

namespace bipednav::perception {

Result<void> Validate(const LidarObstacleConfig& c) {
  if (!(c.min_range >= 0.0) || !(c.max_range > c.min_range)) {
    return MakeError("LidarObstacleConfig: need 0 <= min_range < max_range");
  }
  if (!(c.min_obstacle_height > 0.0)) return MakeError("LidarObstacleConfig: min_obstacle_height must be > 0");
  if (!(c.ground_z + c.min_obstacle_height < c.max_obstacle_height)) {
    return MakeError("LidarObstacleConfig: need ground_z + min_obstacle_height < max_obstacle_height");
  }
  return {};
}

Result<LidarObstacleExtractor> LidarObstacleExtractor::Create(const LidarObstacleConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return LidarObstacleExtractor(c);
}

LidarObstacles LidarObstacleExtractor::Extract(const LidarSweep& sweep, const Eigen::Isometry3d& base_in_odom) const {
  LidarObstacles out;
  const Eigen::Isometry3f t = (base_in_odom * sweep.sensor_to_base).cast<float>();
  const Eigen::Matrix3f r = t.linear();
  out.origin = t.translation();
  out.points_in = sweep.points.size();
  const float min_r2 = static_cast<float>(config_.min_range * config_.min_range);
  const float max_r2 = static_cast<float>(config_.max_range * config_.max_range);
  const float obstacle_z = static_cast<float>(config_.ground_z + config_.min_obstacle_height);
  const float top_z = static_cast<float>(config_.max_obstacle_height);
  for (const LidarPoint& lp : sweep.points) {
    const float r2 = lp.position.squaredNorm();
    if (!(r2 >= min_r2 && r2 <= max_r2)) continue;
    const Eigen::Vector3f q = r * lp.position + out.origin;
    if (q.z() < obstacle_z) {
      out.ground.push_back(q);
    } else if (q.z() <= top_z) {
      out.obstacles.push_back(q);
    }
  }
  return out;
}

}  // namespace bipednav::perception
