# The parameter table alone (headers of the configs only), for the program's registry.
bipednav_library(NAME bipednav_nav_navigator_parameters SOURCES navigator_parameters.cpp DEPS bipednav_nav_common NLopt::nlopt)
bipednav_library(NAME bipednav_nav_navigator
  SOURCES dstar_global_planner.cpp teb_local_planner.cpp mover_mask.cpp costmap_free_space.cpp navigator.cpp
  DEPS bipednav_nav_executive bipednav_nav_mapping bipednav_nav_perception bipednav_nav_localization
       bipednav_nav_planning_dstar bipednav_nav_planning_teb bipednav_nav_planning_passing bipednav_nav_navigator_parameters)
