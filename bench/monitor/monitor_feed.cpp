// tether-monitor-feed: the real monitor server (store, decimation, SSE, the embedded page)
// fed with synthetic 1 kHz data on every stream, in real time, for the dashboard benchmark
// (bench/monitor/dashboard_bench.cjs). The feed is what the DDS listeners push, plus a spike
// every 10 s so the page has something decimation must keep. Prints the address, serves
// until SIGINT/SIGTERM.
//   --late-stream S --late-every P --late-by L   every P s, stream S (telemetry, master,
//       slave, operator, imposed) holds its rows back for L s and then delivers them at once,
//       as a stalled producer does: the stream-fidelity test's late samples.
//   --stop-after T   no data after T s of it (health goes on), so a test can compare what
//       the page assembled with /api/range once nothing changes any more.
#include <pthread.h>
#include <signal.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "runtime/monitor/monitor_server.h"
#include "runtime/monitor/monitor_store.h"

using namespace tether::monitor;

namespace {

struct FeedOptions {
  double rate = 1000.0;
  std::string late_stream;
  double late_every_s = 0.0;
  double late_by_s = 0.0;
  double stop_after_s = 0.0;  // 0: never
};

// A stream's rows held back while it is late: preallocated, so the feed's own pace is kept.
struct Held {
  std::vector<double> t;
  std::vector<std::array<float, 15>> v;
  std::size_t n = 0;
};

// The synthetic rows of tick k, pushed (or, for the late stream in its late window, held).
void push_tick(MonitorStore& store, const FeedOptions& o, int late, Held& held, long k) {
  const double t = static_cast<double>(k) / o.rate;
  const double d = 0.1 - 0.1 * std::cos(M_PI * t / 10) + (k % 10000 == 5000 ? 0.05 : 0.0);
  const float x = static_cast<float>(-0.05 + 0.02 * std::sin(t));
  const std::array<float, 15> rows[kStreams] = {
      {static_cast<float>(d), static_cast<float>(t - d), static_cast<float>(t),
       static_cast<float>(1 + 0.03 * std::sin(M_PI * t / 10)),
       static_cast<float>(0.01 * M_PI * std::sin(M_PI * t / 10)), 1.0f,
       static_cast<float>(1e-4 * std::sin(7 * t)), 6, 2.5, 0.62, 0.1, 900, 7, 0.97, 1},
      {x, static_cast<float>(0.3 * std::sin(3 * t))},
      {x + 1e-4f, static_cast<float>(0.3 * std::sin(3 * t)), x},
      {static_cast<float>(0.3 * std::sin(t))},
      {static_cast<float>(d), static_cast<float>(d / 2), static_cast<float>(d / 2)}};
  const bool holding = late >= 0 && o.late_every_s > 0 && t >= o.late_every_s &&
                       std::fmod(t, o.late_every_s) < o.late_by_s;
  for (int s = 0; s < static_cast<int>(kStreams); ++s) {
    if (s == late && holding && held.n < held.t.size()) {
      held.t[held.n] = t;
      held.v[held.n++] = rows[s];
      continue;
    }
    if (s == late) {
      for (std::size_t i = 0; i < held.n; ++i) {
        store.push(static_cast<Stream>(s), held.t[i], held.v[i].data());
      }
      held.n = 0;
    }
    store.push(static_cast<Stream>(s), t, rows[s].data());
  }
}

void beat(MonitorStore& store, std::size_t components) {
  ComponentStatus h;
  h.state = 2;
  for (std::size_t c = 0; c < components; ++c) {
    store.heard(c, monotonic_now_ns());
    store.set_alive(c, 1, false);
    store.set_health(c, h);
  }
}

int stream_index(const std::string& name) {
  for (std::size_t s = 0; s < kStreams; ++s) {
    if (name == stream_name(static_cast<Stream>(s))) return static_cast<int>(s);
  }
  return -1;
}

}  // namespace

int serve(int argc, char** argv) {
  CLI::App app{"Serve the monitor dashboard with synthetic 1 kHz data"};
  int port = 0;
  FeedOptions o;
  app.add_option("--port", port, "HTTP port on 127.0.0.1 (0: any)");
  app.add_option("--rate", o.rate, "Samples per second per stream")->check(CLI::PositiveNumber);
  app.add_option("--late-stream", o.late_stream, "The stream that is late now and then")
      ->check(CLI::IsMember({"telemetry", "master", "slave", "operator", "imposed"}));
  app.add_option("--late-every", o.late_every_s, "Seconds between two late spells")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--late-by", o.late_by_s, "How late the stream's rows arrive [s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--stop-after", o.stop_after_s, "Seconds of data, then none (0: no end)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  const int late = o.late_stream.empty() ? -1 : stream_index(o.late_stream);

  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);

  RunMeta meta;
  meta.deployment = "synthetic";
  meta.components = {"operator", "master", "slave", "environment", "controller", "relay"};
  meta.period_s = 1.0 / o.rate;
  meta.theta_min = {0, 0.5, 0.3, -20, 0, 0.5, 0.5};
  meta.theta_max = {30, 30, 1.0, 20, 3000, 50, 1.0};
  MonitorStore store(meta, 600.0);
  MonitorServer server(store);
  const int p = server.bind(port);
  std::atomic<bool> done{false};
  std::thread feeder([&] {
    Held held;
    const auto cap = static_cast<std::size_t>(std::ceil(o.late_by_s * o.rate)) + 1;
    held.t.resize(cap);
    held.v.resize(cap);
    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    const long step_ns = static_cast<long>(1e9 / o.rate);
    for (long k = 0; !done.load(); ++k) {
      if (o.stop_after_s <= 0 || static_cast<double>(k) / o.rate <= o.stop_after_s) {
        push_tick(store, o, late, held, k);
      }
      if (k % 100 == 0) beat(store, meta.components.size());
      next.tv_nsec += step_ns;
      while (next.tv_nsec >= 1'000'000'000) {
        next.tv_nsec -= 1'000'000'000;
        ++next.tv_sec;
      }
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    }
  });
  std::thread serving([&] { server.serve(); });
  std::printf("monitor: http://127.0.0.1:%d/ (synthetic %.0f Hz)\n", p, o.rate);
  std::fflush(stdout);
  int sig = 0;
  sigwait(&stop, &sig);
  done.store(true);
  server.stop();
  serving.join();
  feeder.join();
  std::printf("frames sent: %llu\n", static_cast<unsigned long long>(server.frames_sent()));
  return 0;
}

int main(int argc, char** argv) {
  try {
    return serve(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tether-monitor-feed: %s\n", e.what());
    return 1;
  }
}
