# LOAM LiDAR odometry (issue #4, #13): features, de-skew, scan-to-map registration with degeneracy analysis, the carved local map.
bipednav_library(NAME bipednav_nav_odometry
  SOURCES
    so3.cpp
    voxel_filter.cpp
    ground_label.cpp
    feature_extractor.cpp
    deskew.cpp
    neighbour_grid.cpp
    residuals.cpp
    localizability.cpp
    lm_solver.cpp
    registration.cpp
    correspondences.cpp
    range_image.cpp
    feature_map.cpp
    lidar_odometry.cpp
    trajectory_metrics.cpp
  DEPS bipednav_nav_common bipednav_nav_common_parallel)
