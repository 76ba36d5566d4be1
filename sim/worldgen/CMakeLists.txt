# Procedural scenario families for `bipednav generate` (forest, rooms, pedestrians, open), the
# scenario file writer, and the generator that asserts each world valid and feasible.
bipednav_library(NAME bipednav_sim_worldgen
  SOURCES
    family_forest.cpp
    family_open.cpp
    family_pedestrians.cpp
    family_rooms.cpp
    generator.cpp
    scenario_writer.cpp
    world_family.cpp
    world_pieces.cpp
  DEPS bipednav_sim_scenario bipednav_sim_reachability)
