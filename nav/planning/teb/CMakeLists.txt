# Timed-Elastic-Band local planner (Rösmann et al.), solved with NLopt. No MuJoCo/ROS/logging.
bipednav_library(NAME bipednav_nav_planning_teb
  SOURCES
    band.cpp
    costgrid_obstacles.cpp
    feasibility.cpp
    homotopy.cpp
    segment_kinematics.cpp
    teb_config.cpp
    teb_optimizer.cpp
    teb_planner.cpp
    teb_problem.cpp
    term_acceleration.cpp
    term_dynamic_obstacle.cpp
    term_forward_drive.cpp
    term_kinematics_nh.cpp
    term_obstacle.cpp
    term_velocity.cpp
    term_via_point.cpp
  DEPS bipednav_nav_common bipednav_nav_common_parallel NLopt::nlopt)
