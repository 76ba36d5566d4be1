# The localisation filter and its parts (issue 13): consistency against the filter's own model;
# the localiser's deferred fixes against fixes fused on time (issue 14).
bipednav_test(NAME test_localization
  SOURCES test_planar_pose_filter.cpp test_localizer.cpp
  DEPS bipednav_nav_localization bipednav_odometry_testscene
  LABELS unit)
