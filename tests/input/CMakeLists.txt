bipednav_test(NAME bipednav_input_tests
  SOURCES
    test_bounded_file.cpp
    test_bounded_yaml.cpp
    test_yaml_reader.cpp
  DEPS bipednav_sim_input
  LABELS unit)
