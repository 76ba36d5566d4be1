bipednav_library(NAME bipednav_sim_robot
  SOURCES urdf_robot_description.cpp
  DEPS bipednav_nav_common
  PRIVATE_DEPS bipednav_urdfdom)
