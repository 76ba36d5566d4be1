# Point-cloud pre-processing (PCL voxel grid), RANSAC ground segmentation (the paper's algorithm,
# written here) and LiDAR obstacle extraction. Eigen + PCL only.
bipednav_library(NAME bipednav_nav_perception
  SOURCES circle_fit.cpp cloud_filter.cpp depth_median_filter.cpp moving_obstacle_tracker.cpp moving_point_filter.cpp
    ransac_ground_segmenter.cpp lidar_obstacle_extractor.cpp
  DEPS bipednav_nav_common
  PRIVATE_DEPS bipednav_pcl)
