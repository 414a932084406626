add_executable(tether main.cpp sim_command.cpp dds_commands.cpp)
target_link_libraries(tether PRIVATE tether_runtime tether_dds tether_launch CLI11::CLI11 spdlog::spdlog)
