# Navigation modules running against the simulator (label "sim").
bipednav_test(NAME integration_localization_test SOURCES localization_in_sim_test.cpp
  DEPS bipednav_sim_core bipednav_sim_scenario bipednav_nav_localization LABELS sim TIMEOUT 600)
bipednav_test(NAME integration_mapping_test SOURCES mapping_in_sim_test.cpp
  DEPS bipednav_sim_core bipednav_sim_scenario bipednav_nav_mapping bipednav_nav_navigator LABELS sim TIMEOUT 600)
bipednav_program_test(NAME integration_thread_count_test SOURCES thread_count_test.cpp
  DEPS bipednav_tools_cli bipednav_sim_run nlohmann_json::nlohmann_json LABELS sim TIMEOUT 600)
