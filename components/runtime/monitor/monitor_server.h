// The dashboard's HTTP server (cpp-httplib), on 127.0.0.1 only. It serves the bundled page
// (embedded in the binary: works offline, nothing from a CDN) and:
//   GET /api/meta                     the run: mode, deployment, θ bounds, components
//   GET /api/range?from=&to=&b=       min/max buckets of width b over [from, to) (replay)
//   GET /api/stream?b=&window=        server-sent events: the last window at once, then
//                                     every 30 ms the buckets that changed, and health
//   GET /api/health                   per-component health now
#pragma once

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>

#include "runtime/monitor/monitor_store.h"

namespace tether::monitor {

class ServerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Seconds between two live frames (about 33 Hz: above the 20 Hz asked, with room for a
// late frame on a loaded machine).
constexpr double kFramePeriod_s = 0.030;

class MonitorServer {
 public:
  explicit MonitorServer(MonitorStore& store);
  ~MonitorServer();
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  // Binds 127.0.0.1:port (0: a free port); returns the port. Throws ServerError naming the
  // address and the reason (e.g. "127.0.0.1:8765: Address already in use").
  int bind(int port);
  // Blocks until stop(), from any thread; a stop() that came first makes it return at once.
  void serve();
  void stop();
  std::uint64_t frames_sent() const { return frames_.load(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<std::uint64_t> frames_{0};
};

}  // namespace tether::monitor
