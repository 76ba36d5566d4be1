bipednav_benchmark(NAME bipednav_render_bench
  SOURCES render_bench.cpp
  DEPS bipednav_sim_render)
