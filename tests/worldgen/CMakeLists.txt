bipednav_test(NAME bipednav_worldgen_tests
  SOURCES test_generator.cpp test_scenario_writer.cpp
  DEPS bipednav_sim_worldgen
  LABELS unit)
