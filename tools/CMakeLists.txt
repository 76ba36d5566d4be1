# tools/: the `bipednav` program (DESIGN.md §3.2). cli/ holds the bipednav_cli library (argument
# parsing and one source file per subcommand); bipednav_main.cpp only calls cli::RunCli().
bipednav_add_subdirectories(cli)
add_executable(bipednav bipednav_main.cpp)
_bipednav_common(bipednav)
target_link_libraries(bipednav PRIVATE bipednav_cli)
