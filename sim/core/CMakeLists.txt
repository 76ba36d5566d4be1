bipednav_library(NAME bipednav_sim_core
  SOURCES simulation.cpp
  DEPS bipednav_sim_world bipednav_sim_sensors bipednav_sim_safety bipednav_sim_walker)
