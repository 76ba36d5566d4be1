# Reactive pedestrians: the Helbing–Molnár social-force model and the crowd that integrates it.
bipednav_library(NAME bipednav_sim_pedestrians
  SOURCES social_force.cpp pedestrian_crowd.cpp
  DEPS bipednav_sim_scenario Eigen3::Eigen)
