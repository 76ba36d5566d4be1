# The navigation stack: Eigen, PCL and NLopt only (no MuJoCo, YAML, files, sockets or logging).
add_library(bipednav_nav_common INTERFACE)
target_include_directories(bipednav_nav_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(bipednav_nav_common INTERFACE Eigen3::Eigen)
# The small thread pool of the sensor simulation, LOAM and TEB (common/parallel_for.hpp), and the
# localiser's background LOAM match (common/background_task.hpp).
bipednav_library(NAME bipednav_nav_common_parallel SOURCES common/parallel_for.cpp common/background_task.cpp DEPS bipednav_nav_common Threads::Threads)

bipednav_add_subdirectories(perception mapping odometry localization planning executive navigator)
