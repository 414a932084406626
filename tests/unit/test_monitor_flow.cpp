// The live stream's flow control, over a real socket: a page that stops acknowledging gets
// no more than kFramesAhead frames beyond its last acknowledged one, resumes when it
// acknowledges, and loses no bucket across the hold. A stream without an id is not held.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "runtime/monitor/monitor_server.h"
#include "runtime/monitor/monitor_store.h"

namespace tether::monitor {
namespace {

using namespace std::chrono_literals;

// The frames one SSE client has received: seq, k0 and n of each.
struct Received {
  struct Frame {
    long seq, k0, n;
  };
  std::mutex mu;
  std::condition_variable cv;
  std::vector<Frame> frames;
  std::string pending;
  bool stop = false;

  static long number(const std::string& event, const char* key) {
    const std::size_t at = event.find(key);
    return at == std::string::npos ? -1000000 : std::stol(event.substr(at + std::strlen(key)));
  }
  bool feed(const char* data, std::size_t len) {
    std::lock_guard<std::mutex> lock(mu);
    pending.append(data, len);
    for (std::size_t end; (end = pending.find("\n\n")) != std::string::npos;) {
      const std::string event = pending.substr(0, end);
      pending.erase(0, end + 2);
      if (event.rfind("data: ", 0) == 0) {
        frames.push_back(
            {number(event, "\"seq\":"), number(event, "\"k0\":"), number(event, "\"n\":")});
      }
    }
    cv.notify_all();
    return !stop;
  }
  // Waits (bounded) until `pred(frames.size())`.
  template <class Pred>
  bool wait_for(Pred pred, std::chrono::milliseconds bound) {
    std::unique_lock<std::mutex> lock(mu);
    return cv.wait_for(lock, bound, [&] { return pred(frames.size()); });
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(mu);
    return frames.size();
  }
};

class MonitorFlow : public ::testing::Test {
 protected:
  MonitorFlow() : store_(meta(), 10.0), server_(store_) {
    port_ = server_.bind(0);
    serving_ = std::thread([this] { server_.serve(); });
    // Data keeps arriving, as in a live run, so every frame has new buckets.
    feeding_ = std::thread([this] {
      for (long k = 0; !done_; ++k) {
        const float v[15] = {};
        store_.push(Stream::kTelemetry, static_cast<double>(k) * 1e-3, v);
        std::this_thread::sleep_for(1ms);  // the feed's own period, not a wait
      }
    });
  }
  ~MonitorFlow() override {
    done_ = true;
    feeding_.join();
    server_.stop();
    serving_.join();
  }
  static RunMeta meta() {
    RunMeta m;
    m.deployment = "flow";
    m.period_s = 1e-3;
    return m;
  }
  // Reads the stream at `path` on a thread of its own until closed (also on a failed
  // assertion: the destructor closes).
  struct Reader {
    Received r;
    std::thread t;
    Reader(int port, const std::string& path) {
      t = std::thread([this, port, path] {
        httplib::Client c("127.0.0.1", port);
        c.set_read_timeout(10, 0);
        c.Get(path.c_str(), [this](const char* d, std::size_t n) { return r.feed(d, n); });
      });
    }
    ~Reader() { close(); }
    void close() {
      if (!t.joinable()) return;
      {
        std::lock_guard<std::mutex> lock(r.mu);
        r.stop = true;
      }
      t.join();  // the next frame (30 ms) ends the read
    }
  };
  int ack(const std::string& id, long seq) {
    httplib::Client c("127.0.0.1", port_);
    const auto res = c.Get(("/api/ack?id=" + id + "&seq=" + std::to_string(seq)).c_str());
    return res ? res->status : -1;
  }

  MonitorStore store_;
  MonitorServer server_;
  int port_ = 0;
  std::atomic<bool> done_{false};
  std::thread serving_, feeding_;
};

TEST_F(MonitorFlow, APageThatStopsAcknowledgingIsHeldAndResumesWithoutLosingBuckets) {
  Reader reader(port_, "/api/stream?b=0.01&window=1&id=page1");
  Received& r = reader.r;
  // None acknowledged yet: seq 0 .. kFramesAhead - 1 may go.
  const std::size_t ahead = static_cast<std::size_t>(kFramesAhead);
  ASSERT_TRUE(r.wait_for([&](std::size_t n) { return n >= ahead; }, 10s));
  // No acknowledgement: the server holds. Wait until it has held for 10 periods.
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (server_.frames_held() < 10 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(5ms);  // polling a counter the server has no event for
  }
  ASSERT_GE(server_.frames_held(), 10u);
  EXPECT_EQ(r.count(), ahead) << "frames beyond kFramesAhead were sent unacknowledged";

  // Acknowledged: frames flow again.
  EXPECT_EQ(ack("page1", kFramesAhead - 1), 204);
  ASSERT_TRUE(r.wait_for([&](std::size_t n) { return n >= ahead + 3; }, 10s));
  reader.close();
  std::lock_guard<std::mutex> lock(r.mu);
  for (std::size_t i = 1; i < r.frames.size(); ++i) {
    EXPECT_EQ(r.frames[i].seq, r.frames[i - 1].seq + 1);
    // Every frame starts at or before the bucket after the previous frame's last.
    EXPECT_LE(r.frames[i].k0, r.frames[i - 1].k0 + r.frames[i - 1].n) << "frame " << i;
  }
  // The frame after the hold also carries the held periods (>= 10 x 30 ms of wall time; the
  // feed's own clock runs a little slower): at least 10 buckets of 10 ms more than before.
  EXPECT_GE(r.frames[ahead].n, r.frames[ahead - 1].n + 10) << "the first frame after the hold";
}

TEST_F(MonitorFlow, AStreamWithoutAnIdIsNeverHeld) {
  Reader reader(port_, "/api/stream?b=0.01&window=1");
  Received& r = reader.r;
  const std::size_t many = static_cast<std::size_t>(kFramesAhead) * 3;
  EXPECT_TRUE(r.wait_for([&](std::size_t n) { return n >= many; }, 20s));
  reader.close();
  EXPECT_EQ(server_.frames_held(), 0u);
}

TEST_F(MonitorFlow, AcknowledgementsAreChecked) {
  EXPECT_EQ(ack("nobody", 3), 404);
  httplib::Client c("127.0.0.1", port_);
  const auto res = c.Get("/api/ack?id=x");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
}

}  // namespace
}  // namespace tether::monitor
