# Time-aware passing decisions against tracked movers (front / behind / yield / side).
bipednav_library(NAME bipednav_nav_planning_passing
  SOURCES passing_decision.cpp stop_in_time.cpp head_on_offset.cpp bounded_crossing.cpp evasion.cpp
  DEPS bipednav_nav_common Eigen3::Eigen)
