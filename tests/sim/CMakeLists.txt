bipednav_test(NAME sim_model_test SOURCES model_test.cpp
  DEPS bipednav_sim_core bipednav_sim_robot bipednav_urdfdom LABELS sim)
bipednav_test(NAME sim_sensors_test SOURCES sensors_test.cpp
  DEPS bipednav_sim_core LABELS sim)
bipednav_test(NAME sim_walker_test SOURCES walker_test.cpp
  DEPS bipednav_sim_walker LABELS unit)
bipednav_test(NAME sim_world_test SOURCES world_test.cpp
  DEPS bipednav_sim_core LABELS sim)
bipednav_test(NAME sim_proprioceptive_odometry_test SOURCES proprioceptive_odometry_test.cpp
  DEPS bipednav_sim_sensors LABELS unit)
bipednav_test(NAME sim_model_look_test SOURCES model_look_test.cpp
  DEPS bipednav_sim_world bipednav_sim_sensors bipednav_sim_render LABELS sim)
bipednav_test(NAME sim_ray_backends_test SOURCES ray_backends_test.cpp
  DEPS bipednav_sim_sensors LABELS sim)
bipednav_test(NAME sim_parallel_for_test SOURCES parallel_for_test.cpp background_task_test.cpp
  DEPS bipednav_sim_sensors LABELS unit)
bipednav_test(NAME sim_point_grid_test SOURCES point_grid_test.cpp
  DEPS bipednav_sim_world LABELS unit)
