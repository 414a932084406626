# Hosts the components: the lockstep executor, the deployment loader, the run folder.
add_library(tether_runtime
  yaml_reader.cpp
  deployment_loader.cpp
  rtt_trace_file.cpp
  recorder.cpp
  lockstep_executor.cpp
  run_folder.cpp
)
target_include_directories(tether_runtime PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(tether_runtime PUBLIC
  tether_operator tether_master tether_slave tether_environment tether_relay tether_controller
  yaml-cpp spdlog::spdlog)
