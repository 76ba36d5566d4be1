# Closed-loop scenario regression (label "scenario"): every scenarios/*.yaml runs headless through
# `bipednav run`; its metrics are compared against tests/baselines/<name>.json.
add_library(bipednav_regression_check STATIC regression_check.cpp)
_bipednav_common(bipednav_regression_check)
target_link_libraries(bipednav_regression_check PUBLIC nlohmann_json::nlohmann_json)

add_executable(scenario_regression scenario_regression_main.cpp)
_bipednav_common(scenario_regression)
target_link_libraries(scenario_regression PRIVATE bipednav_regression_check)

bipednav_test(NAME regression_check_test SOURCES regression_check_test.cpp
  DEPS bipednav_regression_check LABELS unit)

file(GLOB BIPEDNAV_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(file ${BIPEDNAV_SCENARIOS})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME scenario.${name}
    COMMAND scenario_regression --bipednav $<TARGET_FILE:bipednav> --scenario ${file}
            --baselines ${PROJECT_SOURCE_DIR}/tests/baselines --out ${CMAKE_BINARY_DIR}/scenario_metrics)
  set_tests_properties(scenario.${name} PROPERTIES LABELS scenario TIMEOUT 900)
endforeach()

# Pedestrian archetypes (issue 17: pacing, head-on, overtaking, overtaken, group, stop-in-path,
# doorway; scripted and social-force): label "pedestrians", baselines in tests/baselines/pedestrians.
file(GLOB BIPEDNAV_PEDESTRIAN_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/pedestrians/*.yaml)
foreach(file ${BIPEDNAV_PEDESTRIAN_SCENARIOS})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME pedestrians.${name}
    COMMAND scenario_regression --bipednav $<TARGET_FILE:bipednav> --scenario ${file}
            --baselines ${PROJECT_SOURCE_DIR}/tests/baselines/pedestrians --out ${CMAKE_BINARY_DIR}/scenario_metrics/pedestrians)
  set_tests_properties(pedestrians.${name} PROPERTIES LABELS pedestrians TIMEOUT 900)
endforeach()
