# D* Lite global planner (issue #5): incremental search on the global CostGrid + path smoothing.
bipednav_library(NAME bipednav_nav_planning_dstar
  SOURCES dstar_lite.cpp dstar_lite_map_update.cpp cell_snap.cpp path_smoother.cpp
  DEPS bipednav_nav_common)
