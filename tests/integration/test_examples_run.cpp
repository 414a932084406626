// The example components (examples/) under `tether run`: every instance its own process and
// participant, the PD controller and the CSV logger hosted by the same generic DDS host as
// the paper's components, with nothing of them in components/runtime/ or tools/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "support/process.h"
#include "support/summary.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

constexpr int kDomainExample = 49;

TEST(ExampleRun, SevenProcessesRunThePdBaselineAndTheLoggerWritesWhatTheSlaveSent) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("tether-example-run-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "x_s.csv").string();
  test::Tether run({"run", std::string(TETHER_SOURCE_DIR) + "/examples/pd-baseline.yaml", "--quiet",
                    "--out", (dir / "run").string(), "--set", "duration_s=3", "--set",
                    "dds.domain=" + std::to_string(kDomainExample), "--set",
                    "components.log.path=" + log});
  ASSERT_EQ(run.wait_exit(90), 0) << run.output();
  const std::string summary = test::read_text((dir / "run/summary.json").string());
  EXPECT_NE(summary.find("\"failed\": false"), std::string::npos) << summary;
  std::set<double> pids;
  for (const char* c : {"operator", "master", "slave", "environment", "relay", "pd", "log"}) {
    const double pid = test::json_number(summary, "pid", c);
    ASSERT_TRUE(std::isfinite(pid)) << c << " has no process\n" << summary;
    pids.insert(pid);
  }
  EXPECT_EQ(pids.size(), 7u) << "each instance is its own process";
  // The logger's rows: at most one per tick, on the tick grid, each a position the slave's
  // own table recorded. The logger steps at mid-tick and reads the newest sample, which in
  // lockstep is the slave's of the same tick. In real time it is a neighbour's when a process
  // ran late by less than a period (which the overload verdict, a period late, does not
  // count): the previous tick's when the slave's sample came late, the next tick's when the
  // logger woke late. It writes from the first tick it has a sample, so rows are matched by
  // time.
  const auto t_log = test::csv_column(log, "t");
  const auto x_log = test::csv_column(log, "x");
  const auto t_s = test::csv_column((dir / "run/slave.csv").string(), "t");
  const auto x_s = test::csv_column((dir / "run/slave.csv").string(), "x");
  ASSERT_EQ(t_s.size(), 3001u);
  ASSERT_GT(t_log.size(), 2900u) << "the logger wrote too few rows";
  ASSERT_LE(t_log.size(), 3001u);
  auto is_slaves = [&](double x, long k) {
    if (k < 0 || k >= static_cast<long>(x_s.size())) return false;
    const double xs = x_s[static_cast<std::size_t>(k)];
    return std::abs(x - xs) <= 1e-9 * (1.0 + std::abs(xs));
  };
  constexpr long kNear = 20;  // ticks: a sample up to 20 ms old is still the slave's
  std::size_t same = 0;
  for (std::size_t i = 0; i < t_log.size(); ++i) {
    const long k = std::lround(t_log[i] / 1e-3);
    ASSERT_NEAR(t_log[i], 1e-3 * static_cast<double>(k), 1e-9) << "off the tick grid";
    ASSERT_TRUE(k >= 0 && k < 3001) << t_log[i];
    if (i > 0) {
      ASSERT_GT(t_log[i], t_log[i - 1]);
    }
    bool near = is_slaves(x_log[i], k + 1);
    for (long j = k; j >= k - kNear && !near; --j) near = is_slaves(x_log[i], j);
    ASSERT_TRUE(near) << "row at t = " << t_log[i] << " holds " << x_log[i]
                      << ", which the slave did not send near that tick";
    if (is_slaves(x_log[i], k)) ++same;
  }
  TETHER_SKIP_IF_OVERLOADED(summary);
  // Most rows are the same tick's. Measured on a shared 2-core VM with nothing else of ours
  // running, runs not flagged overloaded: 98.1-99.6 % (misses to either side, as above).
  // 95 % leaves room for that noise and still fails a logger that reads the wrong tick
  // (one tick off in phase gives about none of the same tick).
  EXPECT_GE(static_cast<double>(same), 0.95 * static_cast<double>(t_log.size()))
      << same << " of " << t_log.size() << " rows are the slave's sample of the same tick";
  EXPECT_NE(summary.find("\"diverged\": false"), std::string::npos) << summary;
}

}  // namespace
}  // namespace tether
