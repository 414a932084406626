#include "runtime/monitor/monitor_server.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <thread>

#include "runtime/monitor/assets.h"
#include "runtime/monitor/decimator.h"

namespace tether::monitor {
namespace {

// The most buckets one request may ask for: a few per pixel of a wide screen.
constexpr double kMaxBuckets = 20000;

bool number_param(const httplib::Request& req, const char* name, double& out) {
  if (!req.has_param(name)) return false;
  const std::string s = req.get_param_value(name);
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && std::isfinite(out);
}

void bad_request(httplib::Response& res, const std::string& why) {
  res.status = 400;
  res.set_content("{\"error\":\"" + why + "\"}", "application/json");
}

// One live client of /api/stream.
struct StreamState {
  MonitorStore::Progress sent;  // what this client has been sent of every stream
  bool first = true;
  std::chrono::steady_clock::time_point next = std::chrono::steady_clock::now();
  std::uint64_t seq = 0;
};

// The next event of a stream: the whole window at first; then every bucket that received a
// row since the last frame (a partial bucket again, and a stalled stream's backlog however
// late it arrives), stamped with the frame's sequence and CLOCK_MONOTONIC time.
std::string next_frame(const MonitorStore& store, StreamState& st, double b, double window) {
  double oldest = 0.0;
  const MonitorStore::Progress now = store.progress(st.sent, oldest);
  const std::int64_t k_now = Decimator::bucket_of(now.latest, b);
  const std::int64_t k_window = k_now - static_cast<std::int64_t>(std::ceil(window / b));
  std::int64_t k0 = k_window;
  if (!st.first) {
    k0 = std::isfinite(oldest) ? std::max(k_window, Decimator::bucket_of(oldest, b)) : k_now;
  }
  k0 = std::min(k0, k_now);
  const std::int64_t sent_ns = monotonic_now_ns();
  std::string msg = "data: {\"seq\":" + std::to_string(st.seq++) +
                    ",\"sent\":" + std::to_string(static_cast<double>(sent_ns) * 1e-9) +
                    ",\"reset\":" + (st.first ? "true" : "false") + ",\"frame\":" +
                    store.frame_json(b, k0, static_cast<std::size_t>(k_now - k0 + 1)) +
                    ",\"health\":" + store.health_json(sent_ns) + "}\n\n";
  st.first = false;
  st.sent = now;
  return msg;
}

}  // namespace

struct MonitorServer::Impl {
  explicit Impl(MonitorStore& s) : store(s) {}
  MonitorStore& store;
  httplib::Server svr;
  std::atomic<bool> stopping{false};
  // httplib's stop() does nothing until listen has begun, so a stop that comes first (a
  // Ctrl-C just after start, under load) would be lost and serve() would block for ever.
  // serve() and stop() agree under this lock on which of them was first.
  std::mutex order;
  std::atomic<bool> serving{false};
};

MonitorServer::MonitorServer(MonitorStore& store) : impl_(std::make_unique<Impl>(store)) {
  httplib::Server& svr = impl_->svr;
  Impl* im = impl_.get();
  for (std::size_t i = 0; i < kAssetCount; ++i) {
    const Asset& a = kAssets[i];
    auto handler = [a](const httplib::Request&, httplib::Response& res) {
      res.set_content(reinterpret_cast<const char*>(a.data), a.size, a.type);
    };
    svr.Get(a.path, handler);
    if (std::strcmp(a.path, "/index.html") == 0) svr.Get("/", handler);
  }
  svr.Get("/favicon.ico",
          [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  svr.Get("/api/meta", [im](const httplib::Request&, httplib::Response& res) {
    res.set_content(im->store.meta_json(), "application/json");
  });
  svr.Get("/api/health", [im](const httplib::Request&, httplib::Response& res) {
    res.set_content(im->store.health_json(monotonic_now_ns()), "application/json");
  });
  svr.Get("/api/range", [im](const httplib::Request& req, httplib::Response& res) {
    double from = 0, to = 0, b = 0;
    if (!number_param(req, "from", from) || !number_param(req, "to", to) ||
        !number_param(req, "b", b)) {
      return bad_request(res, "from, to and b (seconds) are required numbers");
    }
    if (!(b > 0) || !(to > from) || (to - from) / b > kMaxBuckets) {
      return bad_request(res, "need b > 0, to > from and at most 20000 buckets");
    }
    const std::int64_t k0 = Decimator::bucket_of(from, b);
    const std::int64_t k1 = Decimator::bucket_of(to, b);
    const std::string body =
        "{\"frame\":" + im->store.frame_json(b, k0, static_cast<std::size_t>(k1 - k0 + 1)) +
        ",\"health\":" + im->store.health_json(monotonic_now_ns()) + "}";
    res.set_content(body, "application/json");
  });
  svr.Get("/api/stream", [this, im](const httplib::Request& req, httplib::Response& res) {
    double b = 0, window = 0;
    if (!number_param(req, "b", b) || !number_param(req, "window", window)) {
      return bad_request(res, "b and window (seconds) are required numbers");
    }
    if (!(b > 0) || window < 1 || window > 3600 || window / b > kMaxBuckets) {
      return bad_request(res, "need b > 0, window in [1, 3600] s and at most 20000 buckets");
    }
    auto st = std::make_shared<StreamState>();
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream", [this, im, st, b, window](std::size_t, httplib::DataSink& sink) {
          if (im->stopping.load()) return false;
          std::this_thread::sleep_until(st->next);
          st->next += std::chrono::microseconds(static_cast<long>(kFramePeriod_s * 1e6));
          // A frame that fell behind (a stalled client) does not try to catch up in a burst.
          const auto now_tp = std::chrono::steady_clock::now();
          if (st->next < now_tp) st->next = now_tp;
          const std::string msg = next_frame(im->store, *st, b, window);
          if (!sink.write(msg.data(), msg.size())) return false;
          frames_.fetch_add(1, std::memory_order_relaxed);
          return !im->stopping.load();
        });
  });
}

MonitorServer::~MonitorServer() {
  stop();
}

int MonitorServer::bind(int port) {
  const std::string where = "127.0.0.1:" + std::to_string(port);
  if (port < 0 || port > 65535) throw ServerError(where + ": not a port number");
  if (port > 0) {
    // A plain bind first, to name the reason (httplib only says that it failed).
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const int rc = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    const int err = errno;
    ::close(fd);
    if (rc != 0) throw ServerError(where + ": cannot listen: " + std::strerror(err));
    if (!impl_->svr.bind_to_port("127.0.0.1", port)) {
      throw ServerError(where + ": cannot listen (address in use?)");
    }
    return port;
  }
  const int p = impl_->svr.bind_to_any_port("127.0.0.1");
  if (p <= 0) throw ServerError("127.0.0.1: cannot listen on any port");
  return p;
}

void MonitorServer::serve() {
  {
    const std::lock_guard<std::mutex> lock(impl_->order);
    if (impl_->stopping.load()) return;  // stopped before it began
    impl_->serving.store(true);
  }
  impl_->svr.listen_after_bind();
  impl_->serving.store(false);
}

void MonitorServer::stop() {
  if (!impl_) return;
  {
    const std::lock_guard<std::mutex> lock(impl_->order);
    impl_->stopping.store(true);
  }
  // serve() may be between the lock and httplib's first statement: a few instructions of a
  // thread that is already running, so yielding to it ends quickly.
  while (impl_->serving.load() && !impl_->svr.is_running()) std::this_thread::yield();
  impl_->svr.stop();
}

}  // namespace tether::monitor
