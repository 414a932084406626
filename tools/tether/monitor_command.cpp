#include "monitor_command.h"

#include <pthread.h>
#include <signal.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <memory>
#include <thread>

#include "dds_commands.h"
#include "runtime/config/deployment_loader.h"
#include "runtime/dds/participant_app.h"
#include "runtime/dds/security_access.h"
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
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
    try {
      dds::check_profiles(dds::profiles_of(d));
      dds::check_reader_profile(d.dds.qos_file, d.dds.monitor_profile);
      if (!keystore_ok(o.deployment, d, {dds::kMonitorParticipant})) return 2;
    } catch (const std::exception& e) {
      const std::string what = e.what();
      const bool mon = what.find("'" + d.dds.monitor_profile + "'") != std::string::npos;
      std::cerr << "error: " << o.deployment << ": " << (mon ? "dds.monitor_profile: " : "dds: ")
                << what << "\n";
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
    // Fast DDS's receive threads inherit this thread's policy when the participant is
    // created: SCHED_FIFO below the components' loops, so the monitor never delays them but
    // is not starved by ordinary processes either (at normal priority, with the six loops and
    // a build on two cores, it lost 2-14 % of the 1 kHz samples; at FIFO 10 none).
    const int prio = std::max(1, d.dds.realtime_priority - 10);
    const bool rt = d.dds.realtime_priority > 0;
    if (rt) {
      sched_param sp{};
      sp.sched_priority = prio;
      const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
      if (rc != 0 && !o.quiet) {
        std::cerr << "monitor: SCHED_FIFO " << prio << " refused (" << std::strerror(rc)
                  << "): receiving at normal priority, samples may be lost under load\n";
      }
    }
    try {
      live = std::make_unique<monitor::LiveSource>(d, *store);
    } catch (const std::exception& e) {
      std::cerr << "error: monitor: " << e.what() << "\n";
      return 1;
    }
    // The HTTP threads (started below) at normal priority: decimating for a browser is not
    // worth preempting anyone for.
    sched_param normal{};
    if (rt) pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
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
