bipednav_test(NAME bipednav_scenario_tests
  SOURCES
    test_footprint.cpp
    test_malformed_scenarios.cpp
    test_obstacle_motion.cpp
    test_scenario_loader.cpp
    test_scenario_limits.cpp
    test_scenario_robustness.cpp
    test_social_force_scenario.cpp
  DEPS bipednav_sim_scenario
  LABELS unit)
if(TARGET bipednav_scenario_tests)
  target_compile_definitions(bipednav_scenario_tests PRIVATE
    BIPEDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
