# What the tools need from the operating system: files written atomically, result lines appended
# atomically, programs run with their output captured.
bipednav_library(NAME bipednav_tools_os
  SOURCES atomic_file.cpp run_capture.cpp
  DEPS bipednav_nav_common)
