# The sensor parameter table alone (headers of the configs only), for the program's registry.
bipednav_library(NAME bipednav_sim_core_parameters SOURCES sensor_parameters.cpp DEPS bipednav_sim_sensors)
bipednav_library(NAME bipednav_sim_core
  SOURCES simulation.cpp
  DEPS bipednav_sim_world bipednav_sim_sensors bipednav_sim_safety bipednav_sim_walker bipednav_sim_pedestrians bipednav_sim_core_parameters)
