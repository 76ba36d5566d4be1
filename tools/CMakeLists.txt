# tools/: the `bipednav` program (docs/cli.md). cli/ holds the bipednav_tools_cli library (argument
# parsing and one source file per subcommand); bipednav_main.cpp only calls cli::RunCli().
bipednav_add_subdirectories(cli)
add_executable(bipednav bipednav_main.cpp)
_bipednav_common(bipednav)
target_link_libraries(bipednav PRIVATE bipednav_tools_cli)
install(TARGETS bipednav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The build tree's pointer to its data folder (the source tree), next to the program; never
# installed (tools/cli/data_dir.hpp).
file(GENERATE OUTPUT $<TARGET_FILE_DIR:bipednav>/${BIPEDNAV_DATA_POINTER_FILE}
  CONTENT "${PROJECT_SOURCE_DIR}\n")
