# LOAM odometry tests (issue #4) against an analytic ray-cast scene (scene_raycaster.*).
add_library(bipednav_odometry_testscene STATIC scene_raycaster.cpp)
target_compile_options(bipednav_odometry_testscene PRIVATE ${BIPEDNAV_WARNINGS})
target_include_directories(bipednav_odometry_testscene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bipednav_odometry_testscene PUBLIC bipednav_nav_common)

bipednav_test(NAME test_odometry
  SOURCES
    test_jacobians.cpp
    test_features.cpp
    test_deskew.cpp
    test_registration.cpp
    test_range_image.cpp
    test_sequence.cpp
    test_metrics_config.cpp
    test_neighbour_grid.cpp
    test_voxel_filter.cpp
  DEPS bipednav_nav_odometry bipednav_odometry_testscene
  LABELS unit)
