# D* Lite global planner tests (issue #5).
bipednav_test(NAME bipednav_dstar_lite_differential_test
  SOURCES dstar_lite_differential_test.cpp
  DEPS bipednav_nav_planning_dstar LABELS unit)
bipednav_test(NAME bipednav_dstar_lite_cases_test
  SOURCES dstar_lite_cases_test.cpp
  DEPS bipednav_nav_planning_dstar LABELS unit)
bipednav_test(NAME bipednav_dstar_path_smoother_test
  SOURCES path_smoother_test.cpp
  DEPS bipednav_nav_planning_dstar LABELS unit)
bipednav_test(NAME bipednav_dstar_lite_map_change_test
  SOURCES dstar_lite_map_change_test.cpp
  DEPS bipednav_nav_planning_dstar LABELS unit)
