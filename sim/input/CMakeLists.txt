# Reading files a user hands us, with limits: regular files of bounded size, YAML checked event by
# event (depth, size, alias expansion, tags) before any node is built, and the strict readers that
# turn YAML nodes into values with `FILE:LINE: KEY.PATH: what is wrong` messages. Used by the
# scenario loader and the parameter overrides (and meant for every future YAML input).
bipednav_library(NAME bipednav_sim_input
  SOURCES
    bounded_file.cpp
    bounded_yaml.cpp
    yaml_reader.cpp
  DEPS bipednav_nav_common yaml-cpp)
