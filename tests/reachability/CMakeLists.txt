bipednav_test(NAME bipednav_reachability_tests
  SOURCES test_clearance_field.cpp test_route_search.cpp
  DEPS bipednav_sim_reachability
  LABELS unit)
