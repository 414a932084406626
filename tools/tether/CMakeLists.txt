add_executable(tether main.cpp sim_command.cpp)
target_link_libraries(tether PRIVATE tether_runtime CLI11::CLI11 spdlog::spdlog)
