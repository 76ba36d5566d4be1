bipednav_test(NAME bipednav_perception_tests
  SOURCES test_ransac_rules.cpp test_ground_segmentation.cpp test_cloud_filter.cpp test_lidar_obstacles.cpp
    test_depth_median_filter.cpp test_moving_obstacle_tracker.cpp test_circle_fit.cpp
  DEPS bipednav_nav_perception
  LABELS unit)
