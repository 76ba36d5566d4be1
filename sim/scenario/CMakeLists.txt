# Scenario files (docs/scenario-format.md): the Scenario struct, the strict loader and the obstacle
# motion schedule.
bipednav_library(NAME bipednav_sim_scenario
  SOURCES
    footprint.cpp
    obstacle_motion.cpp
    scenario_checks.cpp
    scenario_loader.cpp
    scenario_reader.cpp
    world_reader.cpp
  DEPS bipednav_nav_common bipednav_sim_input yaml-cpp)
