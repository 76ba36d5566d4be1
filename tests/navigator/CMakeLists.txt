# The composition layer (nav/navigator): the free-space oracle, the D* Lite and TEB adapters, and
# the Navigator fed by fake sensors, against geometry computed here.
bipednav_test(NAME bipednav_navigator_adapters_test
  SOURCES adapters_test.cpp
  DEPS bipednav_nav_navigator LABELS unit)
bipednav_test(NAME bipednav_navigator_test
  SOURCES navigator_test.cpp
  DEPS bipednav_nav_navigator LABELS unit)
bipednav_test(NAME bipednav_mover_mask_test
  SOURCES mover_mask_test.cpp
  DEPS bipednav_nav_navigator LABELS unit)
