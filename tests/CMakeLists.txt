find_package(GTest REQUIRED)
include(GoogleTest)

# One binary per layer keeps rebuilds small; each test names the behaviour it checks.
add_executable(tether-unit-tests
  unit/test_teleop_model.cpp
  unit/test_matrix_exp.cpp
  unit/test_small_lu.cpp
  unit/test_window_product.cpp
  unit/test_known_delay.cpp
  unit/test_delay_model.cpp
  unit/test_projection.cpp
  unit/test_predictor_exact.cpp
  unit/test_expression.cpp
  unit/test_delay_profile.cpp
  unit/test_rtt_trace_file.cpp
  unit/test_topology.cpp
  unit/test_monitor_decimator.cpp
  unit/test_monitor_plan.cpp
  unit/test_monitor_axes.cpp
  unit/test_monitor_server.cpp
  unit/test_deployment_bounds.cpp
  unit/test_graph_controller.cpp
  unit/test_relay_faults.cpp
  unit/test_command_checks.cpp
  unit/test_table_recovery.cpp
  unit/test_controller_refused.cpp
  unit/test_table_spool.cpp
  unit/test_device_resume.cpp
  unit/test_protocol.cpp
  unit/test_launch_json.cpp
  unit/test_run_inputs.cpp
  unit/test_fault_attribution.cpp
  unit/test_compare_metrics.cpp
  unit/test_watch_bound.cpp
  unit/test_channel_queue.cpp
  unit/test_csv_writer.cpp
  unit/test_discovery_attempts.cpp
  unit/test_multi_axis.cpp
)
# cpp-httplib's client, for the monitor server's test (test_monitor_server.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(tether-unit-tests PRIVATE tether_components tether_model tether_runtime tether_launch
                      tether_monitor tether_soak tether_compare GTest::gtest_main PkgConfig::HTTPLIB)
target_include_directories(tether-unit-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tether-unit-tests PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tether-unit-tests DISCOVERY_TIMEOUT 60)

# Scenario tests: whole runs in the lockstep simulator and the reference replay.
add_executable(tether-scenario-tests
  scenario/test_reference_replay.cpp
)
target_link_libraries(tether-scenario-tests PRIVATE tether_components tether_runtime GTest::gtest_main)
target_include_directories(tether-scenario-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tether-scenario-tests PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tether-scenario-tests DISCOVERY_TIMEOUT 60)
target_sources(tether-scenario-tests PRIVATE
  scenario/test_paper_scenario.cpp
  scenario/test_lockstep_determinism.cpp
  scenario/test_stamped_delay.cpp
  scenario/test_lockstep_restart.cpp
  scenario/test_robust_scenarios.cpp
  scenario/test_fault_scenarios.cpp
  scenario/test_multi_axis_scenarios.cpp
)

# Allocation counting replaces the global operator new: it gets a binary of its own.
add_executable(tether-allocation-tests unit/test_no_allocation.cpp)
target_link_libraries(tether-allocation-tests PRIVATE tether_components tether_runtime tether_monitor
                      GTest::gtest_main)
target_include_directories(tether-allocation-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tether-allocation-tests PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tether-allocation-tests DISCOVERY_TIMEOUT 60)

# The command line as a user runs it.
add_executable(tether-cli-tests cli/test_sim_cli.cpp cli/test_run_cli.cpp cli/test_deploy_cli.cpp
               cli/test_monitor_cli.cpp cli/test_plot_cli.cpp cli/test_soak_cli.cpp
               cli/test_own_folder_cli.cpp cli/test_recording_meta_cli.cpp cli/test_cli_conventions.cpp
               cli/test_run_folder_cli.cpp cli/test_lockstep_soak_cli.cpp
               cli/test_compare_cli.cpp)
if(TETHER_EXAMPLES)
  target_sources(tether-cli-tests PRIVATE cli/test_examples_cli.cpp)
endif()
target_link_libraries(tether-cli-tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(tether-cli-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(tether-cli-tests tether)
target_compile_definitions(tether-cli-tests PRIVATE
  TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TETHER_BIN="$<TARGET_FILE:tether>"
  TETHER_VERSION="${PROJECT_VERSION}")
gtest_discover_tests(tether-cli-tests DISCOVERY_TIMEOUT 60)

# `cmake --install` of this build into a temporary prefix; the installed tether, run from a
# folder of its own, finds its QoS profiles and examples under the prefix (a few seconds).
add_test(NAME cli.InstalledTether
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/installed_tether.sh ${CMAKE_COMMAND}
          ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.InstalledTether PROPERTIES TIMEOUT 120)

# Multi-process tests on loopback. They run alone (RUN_SERIAL): six processes at 1 kHz each
# need the two cores to themselves for the timing checks to mean anything.
add_executable(tether-integration-tests integration/test_distributed.cpp integration/test_kill.cpp
  integration/test_newest_only.cpp integration/test_forged_commands.cpp
  integration/test_relay_faults_run.cpp)
set(tether_integration_suites DistributedRun PaperRun Kill PaperFigs4To6/ConstantDelayRun NewestOnly
    ForgedCommands RelayFaultsRun SixAxisRun)
if(TETHER_EXAMPLES)
  target_sources(tether-integration-tests PRIVATE integration/test_examples_run.cpp
                 integration/test_lockstep_run.cpp)
  list(APPEND tether_integration_suites ExampleRun LockstepRun)
endif()
target_link_libraries(tether-integration-tests PRIVATE tether_components tether_runtime tether_dds GTest::gtest_main)
target_include_directories(tether-integration-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(tether-integration-tests tether tether-security-peer)
target_compile_definitions(tether-integration-tests PRIVATE
  TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TETHER_BIN="$<TARGET_FILE:tether>"
  TETHER_SECURITY_PEER="$<TARGET_FILE:tether-security-peer>")
# One ctest entry per suite, so the 40 s paper run (one SetUpTestSuite) happens once.
foreach(suite ${tether_integration_suites})
  string(REPLACE "/" "." name "integration.${suite}")
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/gtest_skips.sh
           $<TARGET_FILE:tether-integration-tests> --gtest_filter=${suite}.*)
  # A run on an overloaded machine skips its timing checks (support/summary.h): shown skipped.
  set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()

# `tether deploy` across network namespaces of this machine (root; skipped otherwise, and
# shown as skipped: GTEST_SKIP exits 0, which ctest would count as passed).
add_executable(tether-deploy-tests integration/test_deploy.cpp)
target_link_libraries(tether-deploy-tests PRIVATE GTest::gtest_main)
target_include_directories(tether-deploy-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(tether-deploy-tests tether)
target_compile_definitions(tether-deploy-tests PRIVATE
  TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TETHER_BIN="$<TARGET_FILE:tether>")
foreach(suite Deploy DeployRefused DeployFails)
  add_test(NAME integration.${suite} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/gtest_skips.sh
           $<TARGET_FILE:tether-deploy-tests> --gtest_filter=${suite}.*)
  set_tests_properties(integration.${suite} PROPERTIES RUN_SERIAL TRUE TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()

# The QoS file, without creating a participant; the launcher's pure parts.
add_executable(tether-qos-tests unit/test_qos_profiles.cpp unit/test_clock_offsets.cpp)
target_link_libraries(tether-qos-tests PRIVATE tether_components tether_dds tether_launch GTest::gtest_main)
target_compile_definitions(tether-qos-tests PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tether-qos-tests DISCOVERY_TIMEOUT 60)

# End to end in headless Chromium (Debian's chromium, driven by playwright-core from the
# dashboard's npm packages): `tether run` + `tether monitor` + the page. Screenshots in
# build/test-artifacts/monitor/. Exit 77 (no Chromium) is a skip, said so in the output.
add_test(NAME e2e.MonitorInChromium
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/e2e/monitor_e2e.cjs)
set_tests_properties(e2e.MonitorInChromium PROPERTIES
  RUN_SERIAL TRUE TIMEOUT 300 SKIP_RETURN_CODE 77
  ENVIRONMENT "TETHER_BIN=$<TARGET_FILE:tether>;TETHER_SOURCE_DIR=${PROJECT_SOURCE_DIR};ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts/monitor;NODE_PATH=${CMAKE_BINARY_DIR}/web/node_modules;DOMAIN=221")

# Any graph on the dashboard: examples/pd-baseline.yaml live and replayed in headless Chromium
# (domain 222): the curated charts it records, a chart of its own for the PD controller.
if(TETHER_EXAMPLES)
  add_test(NAME e2e.MonitorAnyGraph
    COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/e2e/monitor_any_graph.cjs)
  set_tests_properties(e2e.MonitorAnyGraph PROPERTIES
    RUN_SERIAL TRUE TIMEOUT 240 SKIP_RETURN_CODE 77
    ENVIRONMENT "TETHER_BIN=$<TARGET_FILE:tether>;TETHER_SOURCE_DIR=${PROJECT_SOURCE_DIR};ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts/monitor;NODE_PATH=${CMAKE_BINARY_DIR}/web/node_modules;DOMAIN=222")
endif()

# A run of three axes on the dashboard: deployment/three-axis-box.yaml simulated for 3 s and
# replayed in headless Chromium (no DDS): a line per axis of each quantity in its chart.
add_test(NAME e2e.MonitorAxes
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/e2e/monitor_axes.cjs)
set_tests_properties(e2e.MonitorAxes PROPERTIES
  TIMEOUT 180 SKIP_RETURN_CODE 77
  ENVIRONMENT "TETHER_BIN=$<TARGET_FILE:tether>;TETHER_SOURCE_DIR=${PROJECT_SOURCE_DIR};ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts/monitor;NODE_PATH=${CMAKE_BINARY_DIR}/web/node_modules")

# Live-stream fidelity in headless Chromium: the page against /api/range, with a stream that
# arrives 300 ms late (tether-monitor-feed's synthetic data on the real server and page).
add_test(NAME e2e.MonitorStreamFidelity
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/e2e/stream_fidelity.cjs)
set_tests_properties(e2e.MonitorStreamFidelity PROPERTIES
  TIMEOUT 180 SKIP_RETURN_CODE 77
  ENVIRONMENT "TETHER_FEED_BIN=$<TARGET_FILE:tether-monitor-feed>;NODE_PATH=${CMAKE_BINARY_DIR}/web/node_modules")

# Soak: the CI spec run for real (about 90 s, alone: six 1 kHz processes and faults), then its
# folder re-evaluated with constraints tightened below what it achieved.
set(TETHER_SOAK_CI_DIR ${CMAKE_BINARY_DIR}/soak-ci)
add_test(NAME soak.ci COMMAND sh -c
  "rm -rf '${TETHER_SOAK_CI_DIR}' && exec '$<TARGET_FILE:tether>' soak '${PROJECT_SOURCE_DIR}/tests/soak/ci.yaml' --out '${TETHER_SOAK_CI_DIR}'")
# Labelled `soak`, so `ctest -L soak` runs just the soaks (and `-LE soak` all but them).
set_tests_properties(soak.ci PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 FIXTURES_SETUP soak_ci
                     LABELS soak)
# The same on three axes: the verdict from the tables' per-axis columns (about 25 s).
add_test(NAME soak.three_axes COMMAND sh -c
  "rm -rf '${CMAKE_BINARY_DIR}/soak-three-axes' && exec '$<TARGET_FILE:tether>' soak '${PROJECT_SOURCE_DIR}/tests/soak/three-axes.yaml' --quiet --out '${CMAKE_BINARY_DIR}/soak-three-axes'")
set_tests_properties(soak.three_axes PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 LABELS soak)
add_executable(tether-soak-tests soak/test_soak_check.cpp)
target_link_libraries(tether-soak-tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(tether-soak-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(tether-soak-tests tether)
target_compile_definitions(tether-soak-tests PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TETHER_BIN="$<TARGET_FILE:tether>" TETHER_SOAK_CI_DIR="${TETHER_SOAK_CI_DIR}")
add_test(NAME soak.check COMMAND tether-soak-tests)
set_tests_properties(soak.check PROPERTIES FIXTURES_REQUIRED soak_ci TIMEOUT 300 LABELS soak)

# DDS Security: the keystore (OpenSSL tool as the independent reader), `tether security init`,
# the DdsContext hook (domain 150), secured peers in separate processes on loopback (domains
# 151-155), a loopback capture (domains 156-157; root and tcpdump, skipped otherwise) and
# `tether run` secured from a deployment's keystore (domains 160-164).
add_executable(tether-security-peer security/security_peer.cpp)
target_link_libraries(tether-security-peer PRIVATE tether_security tether_idl CLI11::CLI11)
add_executable(tether-security-tests security/test_keystore.cpp security/test_security_cli.cpp
               security/test_secured_peers.cpp security/test_wire_capture.cpp
               security/test_dds_context_hook.cpp security/test_secured_run.cpp)
target_link_libraries(tether-security-tests PRIVATE tether_security tether_dds tinyxml2::tinyxml2
                      GTest::gtest_main)
target_include_directories(tether-security-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(tether-security-tests tether tether-security-peer)
target_compile_definitions(tether-security-tests PRIVATE
  TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TETHER_BIN="$<TARGET_FILE:tether>"
  TETHER_SECURITY_PEER="$<TARGET_FILE:tether-security-peer>")
gtest_discover_tests(tether-security-tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "security."
  PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

option(TETHER_FUZZ "Build libFuzzer harnesses of the parsers (clang; see tests/fuzz/)" OFF)
add_subdirectory(fuzz)

# A simulated hour of the 1-hour soak's schedule in the lockstep simulator (about 25 s): bounded,
# memory flat, the controller's window product and θ̂ checked once a simulated minute.
add_test(NAME soak.lockstep_hour COMMAND sh -c
  "rm -rf '${CMAKE_BINARY_DIR}/soak-lockstep' && exec '$<TARGET_FILE:tether>' soak '${PROJECT_SOURCE_DIR}/deployment/soak-1h.yaml' --lockstep --quiet --out '${CMAKE_BINARY_DIR}/soak-lockstep'")
set_tests_properties(soak.lockstep_hour PROPERTIES TIMEOUT 300 LABELS soak)
