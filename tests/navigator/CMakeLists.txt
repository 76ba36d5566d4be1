bipednav_test(NAME bipednav_navigator_tests
  SOURCES test_loam_fix_gate.cpp
  DEPS bipednav_nav_navigator
  LABELS unit)
