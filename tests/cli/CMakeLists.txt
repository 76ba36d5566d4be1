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
