# Layered costmaps (obstacle + inflation layers, global growing map, local rolling map) and the
# MapBuilder entry point that feeds them from the perception stage.
bipednav_library(NAME bipednav_nav_mapping
  SOURCES grid_resample.cpp layered_costmap.cpp obstacle_layer.cpp inflation_layer.cpp
          global_map.cpp local_map.cpp map_builder.cpp
  DEPS bipednav_nav_common bipednav_nav_perception)
