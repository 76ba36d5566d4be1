# LOAM odometry benchmark (issue #4): ms per sweep for features, odometry and mapping.
if(TARGET bipednav_odometry_testscene)
  bipednav_benchmark(NAME bench_odometry
    SOURCES bench_odometry.cpp
    DEPS bipednav_nav_odometry bipednav_odometry_testscene)
endif()
