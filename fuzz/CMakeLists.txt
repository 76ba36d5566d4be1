# Fuzz targets: one source file each, defining LLVMFuzzerTestOneInput and checking invariants
# with FUZZ_CHECK (fuzz_check.hpp). For every target
#   - BIPEDNAV_FUZZ=ON (clang, see scripts/fuzz.sh) builds `fuzz_<name>`, the libFuzzer program;
#   - the tests build `fuzz_replay_<name>` (the same code with replay_main.cpp) and a ctest
#     `fuzz_replay.<name>` (label unit) that replays the committed corpus fuzz/corpus/<name>/,
#     the crash regressions fuzz/regressions/<name>/ and the seed directories.
# scripts/fuzz.sh reads the list of targets from ${CMAKE_BINARY_DIR}/fuzz/targets.txt. Adding a
# target (e.g. the sweep manifest reader) is one source file and one bipednav_fuzz_target() line.

add_custom_target(bipednav_fuzz_targets)
set(BIPEDNAV_FUZZ_LIST ${CMAKE_BINARY_DIR}/fuzz/targets.txt)
file(WRITE ${BIPEDNAV_FUZZ_LIST} "# name|corpus|regressions|dictionary|seed dirs (comma separated)\n")

function(bipednav_fuzz_target)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS;SEEDS" ${ARGN})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${A_NAME})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${A_NAME})
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/${A_NAME}.dict)
  if(NOT EXISTS ${dict})
    set(dict "")
  endif()
  string(REPLACE ";" "," seeds "${A_SEEDS}")
  file(APPEND ${BIPEDNAV_FUZZ_LIST} "${A_NAME}|${corpus}|${regressions}|${dict}|${seeds}\n")
  if(BIPEDNAV_FUZZ)
    add_executable(fuzz_${A_NAME} ${A_SOURCES})
    _bipednav_common(fuzz_${A_NAME})
    target_link_libraries(fuzz_${A_NAME} PRIVATE ${A_DEPS})
    target_link_options(fuzz_${A_NAME} PRIVATE -fsanitize=fuzzer)
    add_dependencies(bipednav_fuzz_targets fuzz_${A_NAME})
  endif()
  if(BIPEDNAV_BUILD_TESTS)
    add_executable(fuzz_replay_${A_NAME} ${A_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    _bipednav_common(fuzz_replay_${A_NAME})
    target_link_libraries(fuzz_replay_${A_NAME} PRIVATE ${A_DEPS})
    add_test(NAME fuzz_replay.${A_NAME} COMMAND fuzz_replay_${A_NAME} ${corpus} ${regressions} ${A_SEEDS})
    set_tests_properties(fuzz_replay.${A_NAME} PROPERTIES LABELS unit TIMEOUT 300)
    set_property(GLOBAL APPEND PROPERTY BIPEDNAV_TEST_TARGETS_unit fuzz_replay_${A_NAME})
  endif()
endfunction()

bipednav_fuzz_target(NAME scenario_loader
  SOURCES scenario_loader_fuzz.cpp
  DEPS bipednav_sim_scenario bipednav_tools_cli_parameters
  SEEDS ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/tests/scenario/malformed)

bipednav_fuzz_target(NAME agility_message
  SOURCES agility_message_fuzz.cpp
  DEPS bipednav_sim_digit_link_messages nlohmann_json::nlohmann_json)

bipednav_fuzz_target(NAME sweep_manifest
  SOURCES sweep_manifest_fuzz.cpp
  DEPS bipednav_tools_sweep bipednav_tools_cli_parameters
  SEEDS ${PROJECT_SOURCE_DIR}/fuzz/seeds/sweep_manifest)
