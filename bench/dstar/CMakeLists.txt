# D* Lite repair vs A* from scratch on replayed map-change sequences (issue #5). Not run by ctest.
bipednav_benchmark(NAME bipednav_dstar_bench
  SOURCES dstar_bench.cpp dstar_maintenance_bench.cpp astar.cpp replay_sequence.cpp
  DEPS bipednav_nav_planning_dstar)
