bipednav_library(NAME bipednav_sim_run
  SOURCES scenario_runner.cpp nav_overlay.cpp scenario_extent.cpp
  DEPS bipednav_sim_core bipednav_sim_metrics bipednav_nav_navigator bipednav_sim_render)
