# The fault table of issue 20: how `bipednav` ends on each bad input and each Digit link fault
# (exit status, time to exit, metrics, time from the fault to the stop command). A measurement
# program, not a test: run ./build/bench/faults/fault_table from the repository root.
if(TARGET bipednav_fake_digit)
  add_executable(fault_table fault_table.cpp)
  _bipednav_common(fault_table)
  target_link_libraries(fault_table PRIVATE bipednav_fake_digit nlohmann_json::nlohmann_json)
  target_compile_definitions(fault_table PRIVATE BIPEDNAV_BINARY="$<TARGET_FILE:bipednav>"
                                                 BIPEDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fault_table bipednav)
endif()
