cmake_minimum_required(VERSION 3.22)
project(tether VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the 1 kHz controller and the lockstep simulator are only meaningful
# when optimised, and the benchmarks quote Release figures.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(OpenSSL 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

enable_testing()

add_subdirectory(idl)
add_subdirectory(components)
# Components that live outside components/: the proof that a plug-in needs nothing else.
option(TETHER_EXAMPLES "Build the example components (examples/) into Tether" ON)
if(TETHER_EXAMPLES)
  add_subdirectory(examples)
endif()
add_subdirectory(tools)
add_subdirectory(tests)
add_subdirectory(bench)

# `cmake --install build --prefix P`: P/bin/tether and what it reads at run time. The QoS
# profiles are found beside bin/ (components/runtime/install_paths.cpp); the dashboard is
# embedded in the binary. The example deployments come with their traces, which they name
# relative to themselves.
install(TARGETS tether RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY qos/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tether/qos FILES_MATCHING
        PATTERN "*.xml")
install(DIRECTORY deployment/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tether/deployment)
