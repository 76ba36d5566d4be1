bipednav_benchmark(NAME bipednav_mapping_bench
  SOURCES mapping_bench.cpp
  DEPS bipednav_nav_mapping bipednav_pcl)
