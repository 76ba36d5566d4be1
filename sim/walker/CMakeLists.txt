bipednav_library(NAME bipednav_sim_walker
  SOURCES gait_animator.cpp standin_walker.cpp
  DEPS bipednav_nav_common)
