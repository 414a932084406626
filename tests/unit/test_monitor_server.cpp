// The monitor's HTTP server stops whenever it is told to: also when the stop comes before the
// serving thread has begun to listen (a Ctrl-C just after start on a loaded machine). httplib's
// own stop() is lost then, and `tether monitor` used to hang on such a Ctrl-C.
#include <gtest/gtest.h>

#include <chrono>
#include <future>

#include "runtime/monitor/monitor_server.h"
#include "runtime/monitor/monitor_store.h"

namespace tether::monitor {
namespace {

// Bounded: a serve() that never returns fails the test instead of hanging it. The future is
// left to the caller, whose destructor would join it; `release` stops it first.
bool returns_within(std::future<void>& f, MonitorServer& server, double bound_s) {
  const bool done = f.wait_for(std::chrono::duration<double>(bound_s)) == std::future_status::ready;
  if (!done) server.stop();  // a second stop once it listens, so the test can end
  return done;
}

TEST(MonitorServer, AStopBeforeServeBeginsMakesServeReturnAtOnce) {
  MonitorStore store(RunMeta{}, 1.0);
  MonitorServer server(store);
  ASSERT_GT(server.bind(0), 0);
  server.stop();
  std::future<void> serving = std::async(std::launch::async, [&] { server.serve(); });
  EXPECT_TRUE(returns_within(serving, server, 10.0));
}

TEST(MonitorServer, AStopRightAfterTheServingThreadStartsIsNeverLost) {
  // The window is a few microseconds; many tries make one land in it on most machines (a
  // pass without landing in it proves less, never something false).
  for (int i = 0; i < 200; ++i) {
    MonitorStore store(RunMeta{}, 1.0);
    MonitorServer server(store);
    ASSERT_GT(server.bind(0), 0);
    std::future<void> serving = std::async(std::launch::async, [&] { server.serve(); });
    server.stop();
    ASSERT_TRUE(returns_within(serving, server, 10.0)) << "try " << i;
  }
}

TEST(MonitorServer, AStopWhileListeningEndsServe) {
  MonitorStore store(RunMeta{}, 1.0);
  MonitorServer server(store);
  ASSERT_GT(server.bind(0), 0);
  std::future<void> serving = std::async(std::launch::async, [&] { server.serve(); });
  // Not yet stopped: serve() is still serving (it would have returned otherwise).
  EXPECT_EQ(serving.wait_for(std::chrono::milliseconds(200)), std::future_status::timeout);
  server.stop();
  EXPECT_TRUE(returns_within(serving, server, 10.0));
}

}  // namespace
}  // namespace tether::monitor
