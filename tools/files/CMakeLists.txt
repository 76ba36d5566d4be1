# Files the sweep tools write: whole files atomically, result lines appended atomically.
bipednav_library(NAME bipednav_tools_files
  SOURCES atomic_file.cpp
  DEPS bipednav_nav_common)
