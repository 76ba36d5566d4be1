bipednav_test(NAME metrics_test SOURCES metrics_test.cpp
  DEPS bipednav_sim_metrics nlohmann_json::nlohmann_json LABELS unit)
