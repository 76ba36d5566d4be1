# Every third-party dependency, found once, exposed as imported targets. All come from Debian 12
# packages installed by scripts/install-deps.sh.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PCL 1.13 REQUIRED COMPONENTS common filters kdtree search sample_consensus)
find_package(NLopt 2.7 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only parts (Boost.Random's ziggurat normal)

# PCL: one interface target with its include dirs and libraries, as SYSTEM headers.
add_library(bipednav_pcl INTERFACE)
target_include_directories(bipednav_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(bipednav_pcl INTERFACE ${PCL_LIBRARIES})
target_compile_definitions(bipednav_pcl INTERFACE ${PCL_DEFINITIONS})

# MuJoCo 2.2.2 (Debian ships headers under include/mujoco and libmujoco.so).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
add_library(bipednav_mujoco INTERFACE)
target_include_directories(bipednav_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(bipednav_mujoco INTERFACE ${MUJOCO_LIBRARY})

# Embree 3 (Debian libembree-dev): the default sensor ray-casting backend.
find_package(embree 3.13 REQUIRED)
add_library(bipednav_embree INTERFACE)
target_include_directories(bipednav_embree SYSTEM INTERFACE ${EMBREE_INCLUDE_DIRS})
target_link_libraries(bipednav_embree INTERFACE ${EMBREE_LIBRARY})

# OSMesa for headless rendering.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# FFmpeg libraries for MP4 encoding; libpng for figures.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(PNG REQUIRED)
# Recordings (MCAP): zstd chunk compression, zlib's CRC-32.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(ZLIB REQUIRED)

# urdfdom: Debian's config exports plain variables.
add_library(bipednav_urdfdom INTERFACE)
target_include_directories(bipednav_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(bipednav_urdfdom INTERFACE ${urdfdom_LIBRARIES})

if(BIPEDNAV_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(BIPEDNAV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
