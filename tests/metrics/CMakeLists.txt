bipednav_test(NAME metrics_test SOURCES metrics_test.cpp
  DEPS bipednav_sim_metrics nlohmann_json::nlohmann_json LABELS unit)
bipednav_test(NAME social_metrics_test SOURCES social_metrics_test.cpp DEPS bipednav_sim_safety LABELS unit)
