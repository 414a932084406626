find_package(benchmark REQUIRED)
add_executable(tether-bench bench_controller.cpp bench_simulation.cpp)
target_link_libraries(tether-bench PRIVATE tether_runtime benchmark::benchmark_main)
target_compile_definitions(tether-bench PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
