# Navigation executive (issue #7): Move Base Flex-style get path / execute path / recover state
# machine over abstract planner interfaces. Pure logic on sim time.
bipednav_library(NAME bipednav_nav_executive
  SOURCES executive.cpp executive_config.cpp executive_types.cpp rate_gate.cpp route_change.cpp
  DEPS bipednav_nav_common bipednav_nav_planning_passing)
