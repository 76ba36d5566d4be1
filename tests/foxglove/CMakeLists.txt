# Recordings and the live server checked by readers nobody here wrote (issue 16): node runs the
# official npm packages (@mcap/core, @mcap/nodejs, @mcap/support, @foxglove/schemas,
# @foxglove/ws-protocol, Ajv) pinned by package-lock.json. The setup fixture installs them with
# `npm ci` (ensure-deps.sh). Label foxglove, plus sim for those that run the simulator.
find_program(BIPEDNAV_NODE node)
if(NOT BIPEDNAV_NODE)
  if(DEFINED ENV{CI})
    message(FATAL_ERROR "node is missing: bash scripts/install-deps.sh installs nodejs and npm")
  endif()
  message(WARNING "node not found: the Foxglove/MCAP reader tests are skipped (bash scripts/install-deps.sh)")
  return()
endif()

add_test(NAME foxglove.npm_ci COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ensure-deps.sh)
set_tests_properties(foxglove.npm_ci PROPERTIES FIXTURES_SETUP foxglove_npm LABELS "unit;foxglove" TIMEOUT 600)

function(bipednav_node_test name script labels)
  add_test(NAME foxglove.${name} COMMAND ${BIPEDNAV_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(foxglove.${name} PROPERTIES FIXTURES_REQUIRED foxglove_npm LABELS "${labels}" TIMEOUT 300)
endfunction()

set(run_args --bipednav $<TARGET_FILE:bipednav> --source ${PROJECT_SOURCE_DIR})
bipednav_node_test(read_fixture read_fixture.test.mjs "unit;foxglove" --fixture $<TARGET_FILE:bipednav_mcap_fixture>)
bipednav_node_test(recording recording.test.mjs "sim;foxglove" ${run_args})
bipednav_node_test(interrupted interrupted.test.mjs "sim;foxglove" ${run_args})
bipednav_node_test(live live.test.mjs "sim;foxglove" ${run_args})

# What these tests run, for the per-label build targets (the sanitizer job builds only those).
set_property(GLOBAL APPEND PROPERTY BIPEDNAV_TEST_TARGETS_unit bipednav_mcap_fixture)
set_property(GLOBAL APPEND PROPERTY BIPEDNAV_TEST_TARGETS_sim bipednav)
