cmake_minimum_required(VERSION 3.22)
project(bipednav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BIPEDNAV_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BIPEDNAV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BipednavDependencies)
include(BipednavTargets)

add_subdirectory(nav)
add_subdirectory(sim)
add_subdirectory(tools)

if(BIPEDNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIPEDNAV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
