# Runs the built `bipednav` program (its path comes in as BIPEDNAV_BINARY).
bipednav_test(NAME bipednav_cli_tests
  SOURCES test_bipednav_cli.cpp
  LABELS unit)
if(TARGET bipednav_cli_tests)
  target_compile_definitions(bipednav_cli_tests PRIVATE
    BIPEDNAV_BINARY="$<TARGET_FILE:bipednav>"
    BIPEDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(bipednav_cli_tests bipednav)
endif()

bipednav_test(NAME bipednav_run_tests
  SOURCES test_run_command.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS unit TIMEOUT 300)
if(TARGET bipednav_run_tests)
  target_compile_definitions(bipednav_run_tests PRIVATE
    BIPEDNAV_BINARY="$<TARGET_FILE:bipednav>"
    BIPEDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(bipednav_run_tests bipednav)
endif()

bipednav_test(NAME bipednav_run_video_tests
  SOURCES test_run_video.cpp
  DEPS bipednav_sim_render nlohmann_json::nlohmann_json
  LABELS sim TIMEOUT 300)
if(TARGET bipednav_run_video_tests)
  target_compile_definitions(bipednav_run_video_tests PRIVATE
    BIPEDNAV_BINARY="$<TARGET_FILE:bipednav>"
    BIPEDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(bipednav_run_video_tests bipednav)
endif()
