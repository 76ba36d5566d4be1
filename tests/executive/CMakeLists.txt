# Executive state-machine tests (issue #7) with fake planners.
bipednav_test(NAME bipednav_executive_test
  SOURCES executive_test.cpp
  DEPS bipednav_nav_executive LABELS unit)
bipednav_test(NAME bipednav_executive_recovery_test
  SOURCES executive_recovery_test.cpp
  DEPS bipednav_nav_executive LABELS unit)
bipednav_test(NAME bipednav_executive_parts_test
  SOURCES executive_parts_test.cpp
  DEPS bipednav_nav_executive LABELS unit)
