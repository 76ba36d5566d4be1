# The program's version and git revision, regenerated at every build (a changed revision
# recompiles one file): cmake/BipednavBuildInfo.cmake writes build_info.cpp (build_info.hpp).
set(BIPEDNAV_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(bipednav_build_info_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${BIPEDNAV_BUILD_INFO_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/BipednavBuildInfo.cmake
  BYPRODUCTS ${BIPEDNAV_BUILD_INFO_CPP}
  VERBATIM)
add_library(bipednav_build_info STATIC ${BIPEDNAV_BUILD_INFO_CPP})
_bipednav_common(bipednav_build_info)
add_dependencies(bipednav_build_info bipednav_build_info_source)

# The bipednav command line: one source file per subcommand, registered in cli_app.cpp.
# The parameter registry is a library of its own (the scenario fuzz target links it).
# Its header needs only the option structs (header-only), not the libraries behind them.
bipednav_library(NAME bipednav_tools_cli_parameters
  SOURCES parameters.cpp
  DEPS bipednav_sim_input bipednav_sim_core_parameters bipednav_nav_navigator_parameters Eigen3::Eigen NLopt::nlopt)

bipednav_library(NAME bipednav_tools_cli
  SOURCES
    check_command.cpp
    cli_app.cpp
    config_command.cpp
    data_dir.cpp
    info_command.cpp
    output_paths.cpp
    run_command.cpp
    run_observers.cpp
    run_recording.cpp
    run_card.cpp
    scenario_setup.cpp
    scenario_summary.cpp
    stop_signals.cpp
    generate_command.cpp
    sweep_command.cpp
    report_command.cpp
  DEPS bipednav_tools_cli_parameters bipednav_sim_scenario bipednav_sim_run bipednav_sim_walker bipednav_sim_robot
       bipednav_sim_digit_link bipednav_sim_run_record bipednav_sim_foxglove_ws bipednav_sim_worldgen bipednav_tools_os
       bipednav_tools_sweep bipednav_tools_report bipednav_build_info CLI11::CLI11 nlohmann_json::nlohmann_json)
# Where the data folder is (tools/cli/data_dir.hpp): names and relative paths only, no absolute
# path of this machine.
target_compile_definitions(bipednav_tools_cli PRIVATE
  BIPEDNAV_DATA_POINTER_FILE="${BIPEDNAV_DATA_POINTER_FILE}"
  BIPEDNAV_DATA_DIR_FROM_PROGRAM="${BIPEDNAV_DATA_DIR_FROM_PROGRAM}")
