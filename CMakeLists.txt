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
# Unity build: each target's sources compiled in batches of 8 (one translation unit per batch),
# so the heavy headers (Eigen, PCL, GoogleTest, nlohmann-json, websocketpp) are parsed once per
# batch instead of once per file: a clean build takes about half the CPU time. Turn it OFF for
# quicker incremental rebuilds while editing one file. Names local to a .cpp must therefore be
# unique within their target (see CONTRIBUTING.md).
option(BIPEDNAV_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
set(CMAKE_UNITY_BUILD ${BIPEDNAV_UNITY_BUILD})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BipednavDependencies)
include(BipednavSanitizers)
include(BipednavTargets)
include(BipednavInstall)

if(BIPEDNAV_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(nav)
add_subdirectory(sim)
add_subdirectory(tools)
add_subdirectory(fuzz)

bipednav_install_data(models scenarios tools/card tools/report/plot_report.py)
install(FILES README.md CONTRIBUTING.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(BipednavPackage)

if(BIPEDNAV_BUILD_TESTS)
  add_subdirectory(tests)
  bipednav_label_targets()
endif()
if(BIPEDNAV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
