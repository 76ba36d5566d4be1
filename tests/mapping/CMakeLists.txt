bipednav_test(NAME bipednav_mapping_tests
  SOURCES test_grid.cpp test_obstacle_layer.cpp test_inflation.cpp test_local_map.cpp test_global_map.cpp
          test_map_builder.cpp
  DEPS bipednav_nav_mapping
  LABELS unit)
