find_package(benchmark REQUIRED)
add_executable(tether-bench bench_controller.cpp bench_simulation.cpp bench_table.cpp bench_axes.cpp)
target_link_libraries(tether-bench PRIVATE tether_components tether_runtime benchmark::benchmark_main)
target_compile_definitions(tether-bench PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The 7x7 piece exponential alone: Eigen's exp() against model::expm in one run.
target_sources(tether-bench PRIVATE bench_matrix_exp.cpp)

# tether-dds-bench: two-process latency through raw Fast DDS and the Tether host, loop wake-up
# jitter, and the components' CPU and RSS (bench/dds/; plain main, loopback profiles only).
add_executable(tether-dds-bench
  dds/main.cpp dds/bench_util.cpp dds/pingpong.cpp dds/pingpong_run.cpp dds/jitter.cpp
  dds/components.cpp dds/security_bench.cpp dds/raw_side.cpp)
target_link_libraries(tether-dds-bench PRIVATE tether_components tether_dds tether_security
                      CLI11::CLI11)
target_compile_definitions(tether-dds-bench PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# tether-monitor-feed: the real monitor server with synthetic 1 kHz data, driven by
# bench/monitor/dashboard_bench.cjs (headless Chromium: page memory, server CPU).
add_executable(tether-monitor-feed monitor/monitor_feed.cpp)
target_link_libraries(tether-monitor-feed PRIVATE tether_components tether_monitor CLI11::CLI11)
