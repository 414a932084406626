// kill -9 and SIGSTOP of `tether run`'s processes: who goes safe, how soon, how they come
// back, and that nothing a killed process produced is lost. Each test on its own domain.
#include <gtest/gtest.h>
#include <signal.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "framework/safety.h"
#include "integration/run_support.h"
#include "model/device_dynamics.h"
#include "support/paper.h"
#include "support/process.h"
#include "support/summary.h"

namespace tether {
namespace {

namespace fs = std::filesystem;
using test::json_number;
using test::paper_yaml;
using test::shm_files;
using test::temp_dir;

// Distinct DDS domains, so tests never see each other's participants.
constexpr int kDomainKillRestart = 43;
constexpr int kDomainKill = 44;
constexpr int kDomainKillMaster = 48;
constexpr int kDomainKillTwice = 50;
constexpr int kDomainFreeze = 212;

class Kill : public ::testing::Test {
 protected:
  // Starts a run, kills `component` at_s into it, waits for the end. Without restart it runs
  // on the default profile (SHM + UDP), so the SHM leftovers of a killed process are tested.
  void kill_component(const std::string& component, bool restart, int domain, double at_s = 1.5,
                      const std::vector<std::string>& sets = {"duration_s=4"}) {
    dir_ = temp_dir(component + (restart ? "-kill-restart" : "-kill"));
    std::vector<std::string> args = {
        "run",
        paper_yaml(),
        "--quiet",
        "--out",
        (dir_ / "run").string(),
        "--set",
        std::string("dds.participant_profile=") + (restart ? "loopback_udp" : "loopback"),
        "--set",
        "dds.domain=" + std::to_string(domain)};
    for (const auto& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    if (restart) args.push_back("--restart");
    const auto shm_before = shm_files();
    test::Tether run(args);
    ASSERT_TRUE(run.wait_for("from epoch ", 60)) << run.output();
    ASSERT_TRUE(run.wait_for("\n", 5));
    const auto at = run.output().find("from epoch ");
    const std::int64_t epoch = std::stoll(run.output().substr(at + 11));
    const auto victims = test::children_matching(run.pid(), "component " + component);
    ASSERT_EQ(victims.size(), 1u);
    // Let the loop run (and the controller become active) before the fault.
    const std::int64_t at_ns = epoch + static_cast<std::int64_t>(at_s * 1e9);
    timespec ts{at_ns / 1'000'000'000, at_ns % 1'000'000'000};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    ::kill(victims[0], SIGKILL);
    // Stamped after the kill: a preemption of this (normal priority) process between the two
    // must not count against the components' detection bound.
    kill_s_ = static_cast<double>(test::monotonic_ns() - epoch) * 1e-9;
    exit_code_ = run.wait_exit(60);
    output_ = run.output();
    summary_ = test::read_text((dir_ / "run/summary.json").string());
    // The killed process could not clean up; the launcher must have.
    for (const auto& f : shm_files()) {
      if (!shm_before.count(f)) left_in_shm_.push_back(f);
    }
  }
  void kill_slave(bool restart, int domain) { kill_component("slave", restart, domain); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // The first time at or after the kill that a component's table says safe (on real time).
  double first_safe(const std::string& component, double clock_offset) {
    const std::string f = (dir_ / "run" / (component + ".csv")).string();
    const auto t = test::csv_column(f, "t");
    const auto safe = test::csv_column(f, "safe");
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] + clock_offset >= kill_s_ - 1e-3 && safe[i] > 0.5) return t[i] + clock_offset;
    }
    return std::nan("");
  }
  // The bound the controller's watches applied at the kill: its measured round trip just
  // before it, within [dds.max_input_age_s, dds.max_input_age_cap_s] (framework/safety.h).
  double watch_bound_at_kill() {
    const std::string f = (dir_ / "run/controller.csv").string();
    const auto t = test::csv_column(f, "t");
    const auto d = test::csv_column(f, "d");
    double rt = 0.0;
    for (std::size_t i = 0; i < t.size() && t[i] < kill_s_ - 1e-3; ++i) rt = d[i];
    const runtime::DdsSettings& dds = test::paper_deployment().dds;  // the runs keep its bounds
    return fw::AgeBound{dds.max_input_age_s, dds.max_input_age_cap_s}.at(rt);
  }
  // Safe mode comes on the tick after the bound is exceeded, which the controller (phase 0.5)
  // and a device that reads its flag see within a period more; the rest is the kill's own
  // stamp. The same 4 ms over the bound as the 10 ms of a fixed 6 ms bound.
  static constexpr double kDetectSlack_s = 0.004;
  // When the restarted `component` recorded its first row: the first row after the kill that
  // follows a gap of more than 5 periods (its dead incarnation's last row is before the gap).
  double rejoined(const std::string& component) {
    const auto t = test::csv_column((dir_ / "run" / (component + ".csv")).string(), "t");
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (t[i] > kill_s_ - 0.01 && t[i] - t[i - 1] > 0.005) return t[i];
    }
    return std::nan("");
  }
  // A restart is the launcher seeing the death, a new process, its table from its
  // predecessor's last row, a participant and discovery: 0.1-1 s on this 2-core machine
  // (docs/distributed.md), which a loaded CI machine stretches. 1.5 s bounds that.
  static constexpr double kRestartBound_s = 1.5;
  // Once the restarted device publishes, the controller re-engages on the first samples of
  // both devices stamped after its safe episode began (one relay delay, <= 0.2 s on the
  // paper's profile and 10-45 ms at these kills), and the devices then take its commands
  // (one more delay): 0.5 s bounds two worst-case delays with 0.1 s to spare.
  static constexpr double kRecoveryBound_s = 0.5;

  // Safe mode left by itself within `bound_s` of `from_s`, and not entered again up to just
  // before the end (on the last tick the components stop one after the other, which a peer
  // may see).
  bool recovered(const std::string& component, double from_s, double bound_s) {
    const std::string f = (dir_ / "run" / (component + ".csv")).string();
    const auto t = test::csv_column(f, "t");
    const auto safe = test::csv_column(f, "safe");
    if (t.empty() || !(t.back() >= from_s + bound_s)) return false;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] > from_s + bound_s && t[i] < t.back() - 0.05 && safe[i] > 0.5) {
        ADD_FAILURE() << component << " safe at t = " << t[i] << " (kill at " << kill_s_
                      << ", restarted at " << from_s << ")";
        return false;
      }
    }
    return true;
  }

  fs::path dir_;
  std::vector<std::string> left_in_shm_;
  double kill_s_ = 0.0;
  int exit_code_ = -1;
  std::string output_;
  std::string summary_;
};

// Within the watch's bound: at this kill (1.5 s, a round trip of about 11 ms) the measured
// round trip; at one below 6 ms, within 10 ms as a fixed bound gave.
TEST_F(Kill, SlaveKilledPutsControllerAndMasterInSafeModeWithinTheWatchBoundAndRestartResumes) {
  kill_slave(true, kDomainKillRestart);
  ASSERT_EQ(exit_code_, 0) << output_;
  EXPECT_EQ(json_number(summary_, "restarts", "slave"), 1) << summary_;
  EXPECT_NE(summary_.find("\"failed\": false"), std::string::npos);
  EXPECT_TRUE(left_in_shm_.empty()) << left_in_shm_.size() << " files left in /dev/shm";
  TETHER_SKIP_IF_OVERLOADED(summary_);  // the bounds below are in periods of a 1 kHz loop
  const double ctl = first_safe("controller", 0.5e-3);
  const double mst = first_safe("master", 0.0);
  ASSERT_TRUE(std::isfinite(ctl)) << "controller never entered safe mode";
  ASSERT_TRUE(std::isfinite(mst)) << "master never entered safe mode";
  const double bound = watch_bound_at_kill();
  EXPECT_LE(ctl - kill_s_, bound + kDetectSlack_s) << "bound " << bound;
  EXPECT_LE(mst - kill_s_, bound + kDetectSlack_s) << "bound " << bound;
  EXPECT_GE(json_number(summary_, "safe_episodes", "controller"), 1);
  // Data flows again from the restarted slave: both leave safe mode by themselves.
  const double back = rejoined("slave");
  ASSERT_TRUE(std::isfinite(back)) << "no row of a restarted slave after the kill";
  EXPECT_LE(back - kill_s_, kRestartBound_s);
  EXPECT_TRUE(recovered("controller", back, kRecoveryBound_s));
  EXPECT_TRUE(recovered("master", back, kRecoveryBound_s));
  EXPECT_TRUE(recovered("slave", back, kRecoveryBound_s));
}

TEST_F(Kill, SlaveKilledWithoutRestartFailsTheRunAndSaysWhich) {
  kill_slave(false, kDomainKill);
  EXPECT_NE(exit_code_, 0) << output_;
  EXPECT_NE(output_.find("slave"), std::string::npos);
  EXPECT_NE(output_.find("signal 9"), std::string::npos) << output_;
  EXPECT_NE(summary_.find("\"failed\": true"), std::string::npos) << summary_;
  const double ctl = first_safe("controller", 0.5e-3);
  ASSERT_TRUE(std::isfinite(ctl));
  EXPECT_TRUE(left_in_shm_.empty()) << left_in_shm_.size() << " files left in /dev/shm";
  for (const char* c : {"operator", "master", "environment", "controller", "relay"}) {
    EXPECT_FALSE(test::alive(static_cast<pid_t>(json_number(summary_, "pid", c)))) << c;
  }
  TETHER_SKIP_IF_OVERLOADED(summary_);  // the bound below is in periods of a 1 kHz loop
  EXPECT_LE(ctl - kill_s_, watch_bound_at_kill() + kDetectSlack_s);
}

// The 1-hour soak's failure: a master killed in contact came back 53 m away, having integrated
// its plant from t = 0 under whatever force it had. Now it resumes from its last recorded
// state, advanced across the outage as physics had it (no force rendered, the hand pushing).
TEST_F(Kill, MasterKilledInContactResumesWhereTheOutagesPhysicsTookIt) {
  // The operator pushes into the wall from 1.5 s on and holds 2 N: in contact at the kill, and
  // the hand's law across the outage is then known exactly.
  kill_component("master", true, kDomainKillMaster, 3.0,
                 {"duration_s=5", "operator.intent=[[0, -0.3], [0.5, -0.3], [1.5, 2], [5, 2]]"});
  ASSERT_EQ(exit_code_, 0) << output_;
  EXPECT_EQ(json_number(summary_, "restarts", "master"), 1) << summary_;
  TETHER_SKIP_IF_OVERLOADED(summary_);
  EXPECT_NE(summary_.find("\"diverged\": false"), std::string::npos) << summary_;
  const std::string master = (dir_ / "run/master.csv").string();
  const auto t = test::csv_column(master, "t");
  const auto x = test::csv_column(master, "x");
  const auto v = test::csv_column(master, "v");
  ASSERT_GT(t.size(), 100u);
  // The gap in the master's table: its last row before the kill, its first after.
  std::size_t gap = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] - t[i - 1] > 0.0105) gap = i;
  }
  ASSERT_GT(gap, 0u) << "no outage in master.csv";
  const double t_last = t[gap - 1], t_first = t[gap];
  EXPECT_LE(t_last, kill_s_ + 1e-3);
  const auto st = test::csv_column((dir_ / "run/slave.csv").string(), "t");
  const auto sf = test::csv_column((dir_ / "run/slave.csv").string(), "force");
  double fe_at_kill = 0.0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (st[i] <= t_last) fe_at_kill = sf[i];
  }
  ASSERT_GT(fe_at_kill, 0.5) << "the scenario must be in contact when the master dies";
  // At 3 s the round trip is about 41 ms: the controller's watch allows the cap, 30 ms, and
  // sees the dead master then, not at the 6 ms floor. (Low side: 5 ms for the kill's stamp,
  // taken after the kill by a process of normal priority.)
  const double bound = watch_bound_at_kill();
  EXPECT_EQ(bound, 0.03);
  const double ctl = first_safe("controller", 0.5e-3);
  ASSERT_TRUE(std::isfinite(ctl)) << "controller never entered safe mode";
  EXPECT_GE(ctl - kill_s_, bound - 0.005);
  EXPECT_LE(ctl - kill_s_, bound + kDetectSlack_s);
  // The outage's physics, independently: the master with the arm, no rendered force, the
  // hand's 2 N, RK4 at the device's sub-step from the last recorded row.
  const model::MasterArmDynamics dyn{{1.0, 1.0, 0.0}, {0.35, 5.0, 5.0}};
  model::AxisState s{x[gap - 1], v[gap - 1]};
  const auto acc = [&](double, const model::AxisState& a) { return dyn.acceleration(a, 0.0, 2.0); };
  const long n = std::lround((t_first - t_last) / 1e-4);
  for (long i = 0; i < n; ++i) s = model::rk4_step(s, 0.0, 1e-4, acc);
  EXPECT_NEAR(x[gap], s.x, 1e-6) << "outage " << t_first - t_last << " s from x = " << x[gap - 1];
  EXPECT_NEAR(v[gap], s.v, 1e-6);
  // Back under control: every side leaves safe mode by itself.
  const double back = rejoined("master");
  ASSERT_TRUE(std::isfinite(back)) << "no row of a restarted master after the kill";
  EXPECT_LE(back - kill_s_, kRestartBound_s);
  EXPECT_TRUE(recovered("controller", back, kRecoveryBound_s));
  EXPECT_TRUE(recovered("slave", back, kRecoveryBound_s));
}

// The whole machine held off the CPU for 50 ms (every process of the run stopped at once, as
// when a host takes the CPU from its VM): longer than any watch allows, but every consumer was
// absent too, and the silence it finds while catching up says nothing of its producers. No
// safe episode from it; the loops' missed periods show the freeze was there.
TEST_F(Kill, EveryProcessStoppedAtOnceIsNoSafeEpisode) {
  dir_ = temp_dir("freeze");
  test::Tether run({"run", paper_yaml(), "--quiet", "--out", (dir_ / "run").string(), "--set",
                    "dds.participant_profile=loopback_udp", "--set",
                    "dds.domain=" + std::to_string(kDomainFreeze), "--set", "duration_s=4"});
  ASSERT_TRUE(run.wait_for("from epoch ", 60)) << run.output();
  ASSERT_TRUE(run.wait_for("\n", 5));
  const auto at = run.output().find("from epoch ");
  const std::int64_t epoch = std::stoll(run.output().substr(at + 11));
  const auto all = test::children_matching(run.pid(), "component ");
  ASSERT_EQ(all.size(), 6u);
  // At 2 s (a round trip of 19 ms: the watches allow 19 ms), in free motion.
  const std::int64_t at_ns = epoch + 2'000'000'000LL;
  timespec ts{at_ns / 1'000'000'000, at_ns % 1'000'000'000};
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  // Above the components' SCHED_FIFO priority while it signals them: at normal priority each
  // SIGCONT let a resumed component (catching up 50 ticks) preempt this thread, and the last
  // was resumed 11-18 ms after the first.
  test::FifoAbove fifo(test::paper_deployment().dds.realtime_priority);
  const std::int64_t stop_first = test::monotonic_ns();
  for (pid_t p : all) ::kill(p, SIGSTOP);
  const std::int64_t stop_last = test::monotonic_ns();
  const std::int64_t resume_ns = stop_last + 50'000'000LL;
  timespec rs{resume_ns / 1'000'000'000, resume_ns % 1'000'000'000};
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &rs, nullptr);
  const std::int64_t cont_first = test::monotonic_ns();
  for (pid_t p : all) ::kill(p, SIGCONT);
  const std::int64_t cont_last = test::monotonic_ns();
  fifo.release();
  exit_code_ = run.wait_exit(60);
  summary_ = test::read_text((dir_ / "run/summary.json").string());
  ASSERT_EQ(exit_code_, 0) << run.output();
  // The freeze was there: each loop woke up to 50 ms late and caught up, a missed period a
  // tick until it had (how old its inputs grew depends on who caught up first).
  for (const char* c : {"master", "slave", "controller"}) {
    EXPECT_GE(json_number(summary_, "loop_missed_periods", c), 40) << c << ": " << summary_;
  }
  // "At once" is this process's doing: preempted between two signals (as it may be when it
  // cannot raise its priority), it stops or resumes one process while its peers still run,
  // and their watches rightly see silence. Then this run did not test what it means to.
  const double spread_ms =
      static_cast<double>(std::max(stop_last - stop_first, cont_last - cont_first)) * 1e-6;
  if (spread_ms > 5.0) GTEST_SKIP() << "the processes were stopped " << spread_ms << " ms apart";
  // No safe mode from the freeze: none from its start to well after every loop had caught up
  // (50 ticks at a few microseconds each, then a round trip). A safe episode elsewhere in the
  // run is another story: a single process late by more than a watch allows, which a shared
  // machine may do any time and which this test does not provoke.
  const double from_s = static_cast<double>(stop_first - epoch) * 1e-9 - 1e-3;
  const double to_s = static_cast<double>(cont_last - epoch) * 1e-9 + 0.5;
  for (const char* c : {"operator", "master", "slave", "environment", "controller"}) {
    const std::string f = (dir_ / "run" / (std::string(c) + ".csv")).string();
    const auto t = test::csv_column(f, "t");
    const auto safe = test::csv_column(f, "safe");
    ASSERT_EQ(t.size(), safe.size()) << f;
    ASSERT_FALSE(t.empty()) << f;
    for (std::size_t i = 0; i < t.size(); ++i) {
      ASSERT_FALSE(t[i] >= from_s && t[i] <= to_s && safe[i] > 0.5)
          << c << " safe at t = " << t[i] << " (frozen from " << from_s + 1e-3 << " s for "
          << (cont_last - stop_first) * 1e-6 << " ms)";
    }
  }
}

// A component killed -9 twice in one run loses nothing it produced: every row it recorded
// comes back from its tables in shared memory (table recovery), and no row that was being
// filled when it died is taken for data. What it produced is known independently: the
// controller records the stamp of each slave sample it used, dead incarnations' last ones too.
TEST_F(Kill, SlaveKilledTwiceEveryRowItProducedIsRecoveredAndNoPartialRow) {
  dir_ = temp_dir("slave-kill-twice");
  test::Tether run({"run", paper_yaml(), "--quiet", "--out", (dir_ / "run").string(), "--set",
                    "dds.participant_profile=loopback_udp", "--set",
                    "dds.domain=" + std::to_string(kDomainKillTwice), "--set", "duration_s=5",
                    "--restart"});
  ASSERT_TRUE(run.wait_for("from epoch ", 60)) << run.output();
  ASSERT_TRUE(run.wait_for("\n", 5));
  const auto at = run.output().find("from epoch ");
  const std::int64_t epoch = std::stoll(run.output().substr(at + 11));
  pid_t killed = 0;
  for (double at_s : {1.5, 3.0}) {
    // The slave of now: at the second kill, the process that replaced the first one.
    std::vector<pid_t> slave;
    const std::int64_t until = test::monotonic_ns() + 10'000'000'000LL;
    while ((slave = test::children_matching(run.pid(), "component slave")).size() != 1 ||
           slave[0] == killed) {
      ASSERT_LT(test::monotonic_ns(), until) << "no restarted slave";
      run.wait_for("\x01", 0.01);  // reads the run's output meanwhile
    }
    const std::int64_t at_ns = epoch + static_cast<std::int64_t>(at_s * 1e9);
    timespec ts{at_ns / 1'000'000'000, at_ns % 1'000'000'000};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    killed = slave[0];
    ::kill(killed, SIGKILL);
  }
  exit_code_ = run.wait_exit(60);
  summary_ = test::read_text((dir_ / "run/summary.json").string());
  ASSERT_EQ(exit_code_, 0) << run.output();
  EXPECT_EQ(json_number(summary_, "restarts", "slave"), 2) << summary_;

  const std::string slave = (dir_ / "run/slave.csv").string();
  const auto k = test::csv_column(slave, "k");
  const auto t = test::csv_column(slave, "t");
  const auto x = test::csv_column(slave, "x");
  ASSERT_GT(k.size(), 1000u);
  std::set<long> ticks;
  int gaps = 0;
  for (std::size_t i = 0; i < k.size(); ++i) {
    // A row is whole: its tick and its time agree (a zeroed or half-written row would not),
    // and it comes once, after the one before.
    ASSERT_EQ(k[i], std::round(t[i] / 1e-3)) << "row " << i;
    if (i > 0) {
      ASSERT_GT(k[i], k[i - 1]) << "row " << i;
      if (k[i] - k[i - 1] > 10) ++gaps;
    }
    ticks.insert(std::lround(k[i]));
  }
  EXPECT_EQ(gaps, 2) << "the two outages";
  // Every slave sample the controller used is a row of the slave's table.
  const std::string ctl = (dir_ / "run/controller.csv").string();
  const auto stamp = test::csv_column(ctl, "sample_stamp");
  const auto active = test::csv_column(ctl, "active");
  std::size_t used = 0;
  for (std::size_t i = 0; i < stamp.size(); ++i) {
    if (active[i] < 0.5) continue;
    ++used;
    ASSERT_EQ(ticks.count(std::lround(stamp[i] / 1e-3)), 1u)
        << "the controller used the slave's sample of t = " << stamp[i]
        << " s, which its table lacks";
  }
  EXPECT_GT(used, 1000u);
  // And recording.csv has the slave's rows as its table has them.
  const std::string rec = (dir_ / "run/recording.csv").string();
  const auto rt = test::csv_column(rec, "t");
  const auto rx = test::csv_column(rec, "x_s");
  std::map<long, double> recorded;
  for (std::size_t i = 0; i < rt.size(); ++i) recorded[std::lround(rt[i] / 1e-3)] = rx[i];
  for (std::size_t i = 0; i < k.size(); ++i) {
    const auto it = recorded.find(std::lround(k[i]));
    ASSERT_NE(it, recorded.end()) << "t = " << t[i];
    ASSERT_EQ(it->second, x[i]) << "t = " << t[i];
  }
}

}  // namespace
}  // namespace tether
