#include "monitor_command.h"

#include <pthread.h>
#include <signal.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>
#include <thread>

#include "runtime/dds/component_app.h"
#include "runtime/deployment_loader.h"
#include "runtime/monitor/live_source.h"
#include "runtime/monitor/monitor_server.h"
#include "runtime/monitor/replay_loader.h"

namespace tether::cli {
namespace {

// The longest window the dashboard offers (10 min): the live rings hold that much.
constexpr double kHistory_s = 600.0;

}  // namespace

int run_monitor(const MonitorOptions& o) {
  if (o.replay.empty() == o.deployment.empty()) {
    std::cerr << "error: monitor: give --deployment FILE (the run to watch live: its domain, "
                 "profiles and topics) or --replay RUN_DIR (a finished run folder), not "
              << (o.replay.empty() ? "neither" : "both") << "\n";
    return 2;
  }
  if (!o.replay.empty() && !o.overrides.empty()) {
    std::cerr << "error: monitor: --set applies to --deployment, not to --replay\n";
    return 2;
  }
  runtime::Deployment d;
  std::unique_ptr<monitor::MonitorStore> store;
  if (!o.replay.empty()) {
    try {
      store = monitor::load_replay(o.replay);
    } catch (const monitor::ReplayError& e) {
      std::cerr << "error: --replay: " << e.what() << "\n";
      return 2;
    }
  } else {
    try {
      d = runtime::load_deployment(o.deployment, o.overrides);
      dds::check_profiles(dds::profiles_of(d));
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
    store = std::make_unique<monitor::MonitorStore>(monitor::live_meta(d), kHistory_s);
  }

  // Signals are taken by sigwait below, not by whichever thread they land on.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  monitor::MonitorServer server(*store);
  int port = 0;
  try {
    port = server.bind(o.port);
  } catch (const monitor::ServerError& e) {
    std::cerr << "error: --port: " << e.what() << "\n";
    return 2;
  }
  // Only once the port is ours: a busy port leaves no participant behind.
  std::unique_ptr<monitor::LiveSource> live;
  if (o.replay.empty()) {
    try {
      live = std::make_unique<monitor::LiveSource>(d, *store);
    } catch (const std::exception& e) {
      std::cerr << "error: monitor: " << e.what() << "\n";
      return 1;
    }
  }
  std::thread serving([&] { server.serve(); });
  std::cout << "monitor: http://127.0.0.1:" << port << "/ ("
            << (live ? "live, " + d.name + ", domain " + std::to_string(d.dds.domain)
                     : "replay of " + store->meta().source)
            << ")" << std::endl;
  int sig = 0;
  sigwait(&stop_signals, &sig);
  server.stop();
  serving.join();
  live.reset();
  if (!o.quiet) std::cout << "monitor: stopped (" << server.frames_sent() << " frames sent)\n";
  return 0;
}

}  // namespace tether::cli
