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
  // own table recorded, and never an older one than the row before it (the logger reads the
  // newest sample its port accepted, and a port refuses older ones). The logger steps at
  // mid-tick, so in lockstep that is the slave's sample of the same tick. In real time it is a
  // neighbour's when a process ran late, by as much as it ran late: the previous ticks' while
  // the slave's samples are late, later ticks' while the logger catches up after a late wake.
  // A process stopped for 50 ms (SIGSTOP) gave rows 42 ticks ahead or 9 behind, so how near is
  // a matter of timing, checked below only on a run that kept its rate. It writes from the
  // first tick it has a sample, so rows are matched by time.
  const auto t_log = test::csv_column(log, "t");
  const auto x_log = test::csv_column(log, "x");
  const auto t_s = test::csv_column((dir / "run/slave.csv").string(), "t");
  const auto x_s = test::csv_column((dir / "run/slave.csv").string(), "x");
  ASSERT_EQ(t_s.size(), 3001u);
  ASSERT_GT(t_log.size(), 2900u) << "the logger wrote too few rows";
  ASSERT_LE(t_log.size(), 3001u);
  auto is_slaves = [&](double x, std::size_t k) {
    if (k >= x_s.size()) return false;
    return std::abs(x - x_s[k]) <= 1e-9 * (1.0 + std::abs(x_s[k]));
  };
  std::size_t same = 0;
  std::size_t sent = 0;  // the slave's tick of the previous row's sample
  for (std::size_t i = 0; i < t_log.size(); ++i) {
    const long k = std::lround(t_log[i] / 1e-3);
    ASSERT_NEAR(t_log[i], 1e-3 * static_cast<double>(k), 1e-9) << "off the tick grid";
    ASSERT_TRUE(k >= 0 && k < 3001) << t_log[i];
    if (i > 0) {
      ASSERT_GT(t_log[i], t_log[i - 1]);
    }
    // The earliest tick from the previous row's on that sent this value: if any order of
    // the slave's samples explains the rows, this one does.
    std::size_t j = sent;
    while (j < x_s.size() && !is_slaves(x_log[i], j)) ++j;
    ASSERT_LT(j, x_s.size()) << "row at t = " << t_log[i] << " holds " << x_log[i]
                             << ", which the slave did not send at or after t = " << t_s[sent]
                             << " (the previous row's sample)";
    sent = j;
    if (is_slaves(x_log[i], static_cast<std::size_t>(k))) ++same;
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
