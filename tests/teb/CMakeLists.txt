bipednav_test(NAME test_teb_gradients SOURCES test_teb_gradients.cpp DEPS bipednav_nav_planning_teb LABELS unit)
bipednav_test(NAME test_teb_planner SOURCES test_teb_planner.cpp DEPS bipednav_nav_planning_teb LABELS unit)
bipednav_test(NAME test_teb_band SOURCES test_teb_band.cpp DEPS bipednav_nav_planning_teb LABELS unit)
