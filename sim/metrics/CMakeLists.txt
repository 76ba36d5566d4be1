bipednav_library(NAME bipednav_sim_metrics
  SOURCES timing_stats.cpp run_metrics.cpp
  DEPS bipednav_nav_common
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
