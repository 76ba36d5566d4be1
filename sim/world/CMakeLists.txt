bipednav_library(NAME bipednav_sim_world
  SOURCES mujoco_messages.cpp point_grid.cpp world_xml.cpp world.cpp
  DEPS bipednav_nav_common bipednav_mujoco bipednav_sim_scenario)
