bipednav_benchmark(NAME bipednav_render_bench
  SOURCES render_bench.cpp
  DEPS bipednav_sim_render)
target_compile_definitions(bipednav_render_bench PRIVATE BIPEDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
