bipednav_library(NAME bipednav_sim_safety
  SOURCES planar_distance.cpp safety_monitor.cpp social_metrics.cpp
  DEPS bipednav_sim_world)
