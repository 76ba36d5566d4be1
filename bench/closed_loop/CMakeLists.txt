# Closed-loop benchmark (issue #14): a plain program (not Google Benchmark) printing markdown
# tables; each configuration runs in a forked process.
bipednav_library(NAME bipednav_closed_loop_bench_lib
  SOURCES forest_scenario.cpp isolated_run.cpp measurements.cpp report_table.cpp
  DEPS bipednav_tools_cli bipednav_sim_run nlohmann_json::nlohmann_json)
add_executable(closed_loop_bench closed_loop_bench.cpp)
_bipednav_common(closed_loop_bench)
target_link_libraries(closed_loop_bench PRIVATE bipednav_closed_loop_bench_lib CLI11::CLI11)
