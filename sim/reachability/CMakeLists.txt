# Ground-truth reachability: which obstacles can block the robot for good, the clearance field
# they make, and an A* route search for the robot's footprint over it (scenario generators assert
# feasibility with it; sweeps take the optimal route length from it).
bipednav_library(NAME bipednav_sim_reachability
  SOURCES
    clearance_field.cpp
    route_search.cpp
    scenario_route.cpp
  DEPS bipednav_sim_scenario bipednav_sim_input)
