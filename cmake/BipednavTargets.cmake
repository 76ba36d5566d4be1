# Helpers that give every bipednav target the same flags:
#   bipednav_library(NAME <target> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
#   bipednav_test(NAME <target> SOURCES ... [DEPS ...] [LABELS ...] [TIMEOUT s] [PROPERTIES ...])
#     (PROPERTIES: further ctest properties of every test case, e.g. FIXTURES_REQUIRED name)
#   bipednav_benchmark(NAME <target> SOURCES ... [DEPS ...])
# Our own code is compiled with warnings as errors; third-party headers are SYSTEM includes.

set(BIPEDNAV_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror)

# A target naming a source file that does not exist is a configure error, everywhere (a target
# silently skipped would leave its tests and dependants missing without anyone noticing).
function(_bipednav_sources_exist out)
  foreach(src ${ARGN})
    if(NOT IS_ABSOLUTE ${src})
      set(src ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    endif()
    if(NOT EXISTS ${src})
      message(FATAL_ERROR "missing source file ${src}")
    endif()
  endforeach()
  set(${out} TRUE PARENT_SCOPE)
endfunction()

function(_bipednav_common target)
  target_compile_options(${target} PRIVATE ${BIPEDNAV_WARNINGS})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

function(bipednav_library)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  _bipednav_sources_exist(ok ${A_SOURCES})
  if(NOT ok OR NOT A_SOURCES)
    return()
  endif()
  # Libraries of nav/, sim/ and tools/ are named after their folder (CONTRIBUTING.md, Names):
  # nav/planning/teb -> bipednav_nav_planning_teb[_<part>].
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  if(folder MATCHES "^(nav|sim|tools)(/|$)")
    string(REPLACE "/" "_" stem "bipednav_${folder}")
    if(NOT (A_NAME STREQUAL stem OR A_NAME MATCHES "^${stem}_"))
      message(FATAL_ERROR "library '${A_NAME}' in ${folder}/ must be named ${stem} or ${stem}_<part> (CONTRIBUTING.md)")
    endif()
  endif()
  add_library(${A_NAME} STATIC ${A_SOURCES})
  _bipednav_common(${A_NAME})
  set_target_properties(${A_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${A_NAME} PUBLIC ${A_DEPS} PRIVATE ${A_PRIVATE_DEPS})
endfunction()

function(bipednav_test)
  cmake_parse_arguments(A "" "NAME;TIMEOUT" "SOURCES;DEPS;LABELS;PROPERTIES" ${ARGN})
  _bipednav_sources_exist(ok ${A_SOURCES})
  if(NOT ok)
    return()
  endif()
  add_executable(${A_NAME} ${A_SOURCES})
  _bipednav_common(${A_NAME})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  if(NOT A_LABELS)
    set(A_LABELS unit)
  endif()
  foreach(label ${A_LABELS})
    set_property(GLOBAL APPEND PROPERTY BIPEDNAV_TEST_TARGETS_${label} ${A_NAME})
  endforeach()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  # ::testing::TempDir() is TEST_TMPDIR: the tests' scratch files stay in the build tree (and go
  # with it) instead of piling up in /tmp.
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)
  gtest_discover_tests(${A_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${A_LABELS}" TIMEOUT ${A_TIMEOUT} ENVIRONMENT "TEST_TMPDIR=${CMAKE_BINARY_DIR}/test-tmp/"
               ${A_PROPERTIES}
    DISCOVERY_TIMEOUT 60)
endfunction()

function(bipednav_benchmark)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  _bipednav_sources_exist(ok ${A_SOURCES})
  if(NOT ok)
    return()
  endif()
  add_executable(${A_NAME} ${A_SOURCES})
  _bipednav_common(${A_NAME})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} benchmark::benchmark)
endfunction()

# bipednav_tests_<label>: builds every test program of that label (e.g. the sanitizer job builds
# only bipednav_tests_unit and bipednav_tests_sim). Call once, after every test is defined.
function(bipednav_label_targets)
  foreach(label unit sim scenario)
    get_property(targets GLOBAL PROPERTY BIPEDNAV_TEST_TARGETS_${label})
    add_custom_target(bipednav_tests_${label})
    if(targets)
      add_dependencies(bipednav_tests_${label} ${targets})
    endif()
  endforeach()
endfunction()

# Adds every immediate sub-directory of the current source dir that has a CMakeLists.txt, in
# the given order first, then any others alphabetically.
function(bipednav_add_subdirectories)
  set(done "")
  foreach(sub ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
      add_subdirectory(${sub})
      list(APPEND done ${sub})
    endif()
  endforeach()
  file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(sub ${children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${sub} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
      list(FIND done ${sub} seen)
      if(seen EQUAL -1)
        add_subdirectory(${sub})
      endif()
    endif()
  endforeach()
endfunction()

# A test that runs the built `bipednav` program, as a user would: same arguments as
# bipednav_test; the program's path and the source tree come in as BIPEDNAV_BINARY and
# BIPEDNAV_SOURCE_DIR, and the program is built before the test.
function(bipednav_program_test)
  cmake_parse_arguments(A "" "NAME" "" ${ARGN})
  bipednav_test(${ARGN})
  if(TARGET ${A_NAME})
    target_compile_definitions(${A_NAME} PRIVATE
      BIPEDNAV_BINARY="$<TARGET_FILE:bipednav>"
      BIPEDNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${A_NAME} bipednav)
  endif()
endfunction()
