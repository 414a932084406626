// The monitor's HTTP server stops whenever it is told to: also when the stop comes before the
// serving thread has begun to listen (a Ctrl-C just after start on a loaded machine). httplib's
// own stop() is lost then, and `tether monitor` used to hang on such a Ctrl-C.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

#include "runtime/monitor/monitor_server.h"
#include "runtime/monitor/monitor_store.h"

// Last: its <resolv.h> defines _res, a name Eigen (in the headers above) uses.
#include <httplib.h>

namespace tether::monitor {
namespace {

// Bounded: a serve() that has not returned fails the test. A second stop then ends it once it
// listens, so that the future's destructor (which joins) does not hang the test (if that stop
// were lost too, ctest's timeout would end it).
bool returns_within(std::future<void>& f, MonitorServer& server, double bound_s) {
  const bool done = f.wait_for(std::chrono::duration<double>(bound_s)) == std::future_status::ready;
  if (!done) server.stop();  // a second stop once it listens, so the test can end
  return done;
}

// An HTTP answer from 127.0.0.1:port within bound_s: serve() is serving (a connection alone
// would only reach the kernel's backlog, which bind() already opened).
bool answers(int port, double bound_s) {
  httplib::Client client("127.0.0.1", port);
  client.set_connection_timeout(1);
  client.set_read_timeout(1);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(bound_s);
  while (std::chrono::steady_clock::now() < until) {
    if (const auto res = client.Get("/api/health")) return res->status == 200;
    std::this_thread::yield();
  }
  return false;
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
  const int port = server.bind(0);
  ASSERT_GT(port, 0);
  std::future<void> serving = std::async(std::launch::async, [&] { server.serve(); });
  ASSERT_TRUE(answers(port, 10.0)) << "serve() never answered";
  server.stop();
  EXPECT_TRUE(returns_within(serving, server, 10.0));
}

}  // namespace
}  // namespace tether::monitor
