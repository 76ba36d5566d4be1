bipednav_library(NAME bipednav_sim_sensors
  SOURCES ray_caster.cpp mujoco_ray_caster.cpp culled_ray_caster.cpp ray_primitives.cpp embree_scene.cpp
          embree_ray_caster.cpp ray_caster_factory.cpp lidar_sim.cpp depth_camera_sim.cpp
          proprioceptive_odometry_sim.cpp
  DEPS bipednav_nav_common bipednav_nav_common_parallel bipednav_mujoco bipednav_embree bipednav_sim_world Boost::headers Threads::Threads)
