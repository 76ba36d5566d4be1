bipednav_add_subdirectories(dstar teb passing)
