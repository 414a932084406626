# Configuration, the component graph, the lockstep host and what a run writes.
add_library(tether_runtime
  config/yaml_reader.cpp
  config/param_reader.cpp
  config/delay_specs.cpp
  config/rtt_trace_file.cpp
  config/relay_fault_loader.cpp
  config/deployment_dds.cpp
  config/deployment_topology.cpp
  config/graph_form.cpp
  config/graph_controller.cpp
  config/shorthand.cpp
  config/deployment_loader.cpp
  graph/graph.cpp
  record/layout.cpp
  record/row_assembler.cpp
  record/csv_writer.cpp
  record/columns_meta.cpp
  record/metrics.cpp
  record/run_folder.cpp
  record/run_inputs.cpp
  sim/lockstep_executor.cpp
  introspect/describe.cpp
  config/install_paths.cpp
)
# The default QoS file (config/install_paths.cpp): the source tree's qos/ for a binary of this build,
# share/tether/qos beside bin/ for an installed one (GNUInstallDirs, see the top CMakeLists).
file(RELATIVE_PATH tether_qos_from_bin /prefix/${CMAKE_INSTALL_BINDIR}
     /prefix/${CMAKE_INSTALL_DATADIR}/tether/qos)
set_property(SOURCE config/install_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TETHER_BUILD_QOS_DIR="${PROJECT_SOURCE_DIR}/qos"
  TETHER_INSTALL_QOS_DIR_FROM_BIN="${tether_qos_from_bin}")
target_include_directories(tether_runtime PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(tether_runtime PUBLIC tether_framework yaml-cpp spdlog::spdlog
                      nlohmann_json::nlohmann_json Threads::Threads)

# Binaries link the component kinds themselves (tether_components): the shorthand reads the
# six paper components' parameters, and every kind must register before main().

# The DDS host: one participant per component instance, QoS from the deployment's profiles.
add_library(tether_dds
  dds/dds_context.cpp
  dds/table_room.cpp
  dds/periodic_loop.cpp
  dds/wire_types.cpp
  dds/participant_app.cpp
  dds/component_host.cpp
  dds/relay_host.cpp
  dds/table_last_row.cpp
  dds/security_access.cpp
)
target_link_libraries(tether_dds PUBLIC tether_runtime tether_idl tether_security tether_wires)

# The launcher of `tether run`, `launch` and `deploy`: processes, the line protocol
# (launch/protocol.h), one run lifecycle for both kinds of member, merging their tables.
add_library(tether_launch
  launch/child_process.cpp
  launch/line_input.cpp
  launch/process_set.cpp
  launch/upstream.cpp
  launch/run_lifecycle.cpp
  launch/component_members.cpp
  launch/host_keys.cpp
  launch/host_members.cpp
  launch/discovery_server.cpp
  launch/component_names.cpp
  launch/json_files.cpp
  launch/component_stats.cpp
  launch/clock_offsets.cpp
  launch/host_check.cpp
  launch/run_outputs.cpp
  launch/gather.cpp
  launch/launcher.cpp
  launch/deploy.cpp
  launch/merge.cpp
  launch/table_recovery.cpp
  launch/table_spool.cpp
)
target_link_libraries(tether_launch PUBLIC tether_runtime nlohmann_json::nlohmann_json)
add_subdirectory(monitor)
add_subdirectory(security)

# `tether soak`: a spec, faults on schedule, the live view and the report.
add_library(tether_soak soak/soak_spec.cpp soak/soak_monitor.cpp soak/live_view.cpp
  soak/soak_csv.cpp soak/soak_evaluate.cpp soak/fault_attribution.cpp soak/soak_report.cpp
  soak/svg_plot.cpp soak/lockstep_soak.cpp)
target_link_libraries(tether_soak PUBLIC tether_runtime tether_dds tether_launch)
