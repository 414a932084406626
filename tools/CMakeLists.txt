add_subdirectory(tether)
