# Runs the built `bipednav` program (its path comes in as BIPEDNAV_BINARY).
bipednav_program_test(NAME bipednav_cli_tests
  SOURCES test_bipednav_cli.cpp
  LABELS unit)

bipednav_program_test(NAME bipednav_run_tests
  SOURCES test_run_command.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS unit TIMEOUT 300)

bipednav_program_test(NAME bipednav_run_video_tests
  SOURCES test_run_video.cpp
  DEPS bipednav_sim_render nlohmann_json::nlohmann_json
  LABELS sim TIMEOUT 300)

bipednav_program_test(NAME bipednav_run_record_tests
  SOURCES test_run_record.cpp
  LABELS unit TIMEOUT 120)

bipednav_program_test(NAME bipednav_run_card_tests
  SOURCES test_run_card.cpp
  DEPS bipednav_sim_render nlohmann_json::nlohmann_json
  LABELS sim TIMEOUT 300)

# Signals and output paths: runs a scenario and ends it from outside.
bipednav_program_test(NAME bipednav_run_robustness_tests
  SOURCES test_run_robustness.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS sim TIMEOUT 300)

bipednav_program_test(NAME bipednav_sweep_cli_tests
  SOURCES test_sweep_commands.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS sim TIMEOUT 300)

# The parameter table shared by the registry and the validating factories.
bipednav_test(NAME bipednav_parameter_table_test
  SOURCES test_parameter_table.cpp
  DEPS bipednav_tools_cli_parameters bipednav_nav_navigator bipednav_sim_core
  LABELS unit)
