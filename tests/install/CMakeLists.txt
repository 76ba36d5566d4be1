# Install and package tests (label "install"). Two ctest fixtures prepare what the tests read:
#   install.stage    DESTDIR=build/install_test/stage cmake --install build --prefix /opt/bipednav
#   install.package  cpack -G DEB of the build tree into build/install_test/package
# (stage.cmake). Both read the build tree's install rules, so they take one lock.
set(BIPEDNAV_INSTALL_TEST_DIR ${CMAKE_BINARY_DIR}/install_test)
set(BIPEDNAV_INSTALL_TEST_PREFIX /opt/bipednav)

add_test(NAME install.stage
  COMMAND ${CMAKE_COMMAND} -DMODE=install -DBUILD_DIR=${CMAKE_BINARY_DIR} -DOUT=${BIPEDNAV_INSTALL_TEST_DIR}/stage
          -DPREFIX=${BIPEDNAV_INSTALL_TEST_PREFIX} -P ${CMAKE_CURRENT_SOURCE_DIR}/stage.cmake)
add_test(NAME install.package
  COMMAND ${CMAKE_COMMAND} -DMODE=package -DBUILD_DIR=${CMAKE_BINARY_DIR} -DOUT=${BIPEDNAV_INSTALL_TEST_DIR}/package
          -DCPACK=${CMAKE_CPACK_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/stage.cmake)
set_tests_properties(install.stage PROPERTIES LABELS install FIXTURES_SETUP bipednav_installed
  RESOURCE_LOCK bipednav_install_rules TIMEOUT 120)
set_tests_properties(install.package PROPERTIES LABELS install FIXTURES_SETUP bipednav_package
  RESOURCE_LOCK bipednav_install_rules TIMEOUT 300)

bipednav_test(NAME data_dir_test SOURCES data_dir_test.cpp DEPS bipednav_tools_cli LABELS unit)

bipednav_program_test(NAME build_info_test SOURCES build_info_test.cpp LABELS install)
if(TARGET build_info_test)
  target_compile_definitions(build_info_test PRIVATE BIPEDNAV_CMAKE="${CMAKE_COMMAND}"
    BIPEDNAV_BUILD_INFO_SCRIPT="${PROJECT_SOURCE_DIR}/cmake/BipednavBuildInfo.cmake")
endif()

bipednav_program_test(NAME install_test
  SOURCES install_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS install TIMEOUT 300
  PROPERTIES FIXTURES_REQUIRED bipednav_installed)
bipednav_program_test(NAME package_test
  SOURCES package_test.cpp
  LABELS install TIMEOUT 120
  PROPERTIES FIXTURES_REQUIRED bipednav_package)
foreach(target install_test package_test)
  if(TARGET ${target})
    target_compile_definitions(${target} PRIVATE
      BIPEDNAV_BINARY_DIR="${CMAKE_BINARY_DIR}"
      BIPEDNAV_VERSION="${PROJECT_VERSION}"
      BIPEDNAV_INSTALL_STAGE="${BIPEDNAV_INSTALL_TEST_DIR}/stage"
      BIPEDNAV_INSTALL_PREFIX="${BIPEDNAV_INSTALL_TEST_PREFIX}"
      BIPEDNAV_PACKAGE_DIR="${BIPEDNAV_INSTALL_TEST_DIR}/package")
  endif()
endforeach()
