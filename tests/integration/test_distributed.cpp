// `tether run`: six processes and participants on loopback, each test on its own domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "integration/run_support.h"
#include "model/delay_profile.h"
#include "model/known_delay.h"
#include "runtime/sim/lockstep_executor.h"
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

// Distinct DDS domains, so tests never see each other's participants (the kill tests' are
// in test_kill.cpp).
constexpr int kDomainShortRun = 41;
constexpr int kDomainPaper = 42;
constexpr int kDomainDiverge = 45;  // and the next two

TEST(DistributedRun, SixProcessesDiscoverRunAndLeaveNothingBehind) {
  const fs::path dir = temp_dir("short");
  const auto shm_before = shm_files();
  test::Tether run({"run", paper_yaml(), "--quiet", "--out", (dir / "run").string(), "--set",
                    "duration_s=3", "--set", "dds.domain=" + std::to_string(kDomainShortRun)});
  ASSERT_EQ(run.wait_exit(60), 0) << run.output();
  // --quiet: the folder's path alone on its line (R=$(tether run F --quiet) works).
  const std::string line = (dir / "run").string() + "\n";
  EXPECT_TRUE(run.output().rfind(line, 0) == 0 ||
              run.output().find("\n" + line) != std::string::npos)
      << run.output();
  EXPECT_EQ(run.output().find("run folder: "), std::string::npos) << run.output();
  // Self-contained: the QoS profile file it ran with is kept, and the resolved deployment
  // names the copy.
  EXPECT_TRUE(fs::is_regular_file(dir / "run/inputs/tether.xml"));
  EXPECT_NE(test::read_text((dir / "run/deployment.resolved.yaml").string())
                .find("qos_file: inputs/tether.xml"),
            std::string::npos);
  const std::string summary = test::read_text((dir / "run/summary.json").string());
  EXPECT_NE(summary.find("\"mode\": \"run\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"failed\": false"), std::string::npos) << summary;
  std::set<double> pids;
  for (const char* c : {"operator", "master", "slave", "environment", "controller", "relay"}) {
    const double pid = json_number(summary, "pid", c);
    ASSERT_TRUE(std::isfinite(pid)) << c;
    pids.insert(pid);
    EXPECT_FALSE(test::alive(static_cast<pid_t>(pid))) << c << " left running";
    for (const char* key :
         {"deadline_misses", "samples_in", "samples_out", "max_input_age_ms", "cpu_s", "rss_mb"}) {
      EXPECT_TRUE(std::isfinite(json_number(summary, key, c))) << c << "." << key;
    }
    EXPECT_GT(json_number(summary, "rss_mb", c), 1.0) << c;
  }
  EXPECT_EQ(pids.size(), 6u) << "each component is its own process";
  // Each table explains itself: <component>.meta.json names its columns, in order.
  for (const char* c : {"operator", "master", "slave", "environment", "controller", "relay"}) {
    const std::string csv = (dir / "run" / (std::string(c) + ".csv")).string();
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    const std::string meta =
        test::read_text((dir / "run" / (std::string(c) + ".meta.json")).string());
    std::stringstream cols(header);
    std::size_t at = 0, n = 0;
    for (std::string col; std::getline(cols, col, ','); ++n) {
      at = meta.find("\"name\": \"" + col + "\"", at);
      ASSERT_NE(at, std::string::npos) << c << ": column " << col << " not in order in " << meta;
    }
    EXPECT_GE(n, 3u) << c;  // k, t, safe at least
  }
  EXPECT_EQ(json_number(summary, "ticks", "controller"), 3001);
  EXPECT_EQ(test::csv_column((dir / "run/recording.csv").string(), "x_m").size(), 3001u);
  EXPECT_FALSE(std::isnan(json_number(summary, "rms_xm_minus_xs_m")));
  // Clean participant deletion: nothing new stays in /dev/shm.
  std::vector<std::string> left;
  for (const auto& f : shm_files()) {
    if (!shm_before.count(f)) left.push_back(f);
  }
  EXPECT_TRUE(left.empty()) << left.size() << " new files in /dev/shm, e.g. " << left.front();
}

// One 40 s run of the paper's scenario serves several checks.
class PaperRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(temp_dir("paper"));
    // The controller records its inputs exactly, for the replay below.
    test::Tether run({"run", paper_yaml(), "--quiet", "--out", (*dir_ / "run").string(), "--set",
                      "dds.domain=" + std::to_string(kDomainPaper), "--set",
                      "controller.record_inputs=true"});
    exit_code_ = run.wait_exit(120);
    output_ = new std::string(run.output());
    summary_ = new std::string(test::read_text((*dir_ / "run/summary.json").string()));
    episodes_ = 0;
    diag_ = new std::string("safe episodes:");
    std::string missed = "; missed periods:";
    for (const char* c : {"operator", "master", "slave", "environment", "controller", "relay"}) {
      const double e = json_number(*summary_, "safe_episodes", c);
      if (std::isfinite(e)) episodes_ += static_cast<int>(e);
      *diag_ += std::string(" ") + c + " " + std::to_string(static_cast<int>(e));
      missed += std::string(" ") + c + " " +
                std::to_string(static_cast<long>(json_number(*summary_, "loop_missed_periods", c)));
    }
    *diag_ += missed;
    *diag_ += "; worst late periods " +
              std::to_string(json_number(*summary_, "late_periods_max_fraction"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete output_;
    delete summary_;
    delete diag_;
  }
  static std::string recording() { return (*dir_ / "run/recording.csv").string(); }
  static fs::path* dir_;
  static int exit_code_;
  static std::string* output_;
  static std::string* summary_;
  static int episodes_;       // safe episodes of all components
  static std::string* diag_;  // them and the late periods, for every failure message
};
fs::path* PaperRun::dir_ = nullptr;
int PaperRun::exit_code_ = -1;
std::string* PaperRun::output_ = nullptr;
std::string* PaperRun::summary_ = nullptr;
int PaperRun::episodes_ = 0;
std::string* PaperRun::diag_ = nullptr;

// What every timing check below assumes: each loop ran under SCHED_FIFO. Without it (no
// CAP_SYS_NICE, an RT throttle of 0) the run is another experiment, and says so as such.
TEST_F(PaperRun, EveryLoopRanUnderSchedFifo) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  for (const char* c : {"operator", "master", "slave", "environment", "controller", "relay"}) {
    EXPECT_EQ(json_number(*summary_, "sched_fifo", c), 1.0)
        << "environment: " << c << " ran without SCHED_FIFO (dds.realtime_priority refused); "
        << *diag_;
  }
}

// "The same controller" whatever the machine's timing did to the run: the controller's table
// holds what each step took in and gave out, exactly. Replayed through Controller::step in this
// process, it must give the same commands and θ̂ at every tick it stepped.
TEST_F(PaperRun, TheControllerReplaysItsRecordedInputsToTheSameCommandsAndEstimates) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  std::vector<std::string> names = {"k",    "safe", "in_refused", "in_frozen", "in_suspend_since",
                                    "f_cs", "f_cm"};
  for (int j = 1; j <= 7; ++j) names.push_back("theta" + std::to_string(j));
  const char* const fields[] = {"has",         "stamp",           "x",
                                "v",           "force",           "has_command",
                                "command_seq", "command_sent_at", "command_applied_at"};
  for (const char* dev : {"master", "slave"}) {
    for (const char* f : fields) names.push_back(std::string("in_") + dev + "_" + f);
  }
  const auto c = test::csv_columns((*dir_ / "run/controller.csv").string(), names);
  for (std::size_t n = 0; n < names.size(); ++n) {
    ASSERT_EQ(c[n].size(), c[0].size()) << names[n] << " is not a whole column of controller.csv";
  }
  ASSERT_GT(c[0].size(), 1000u) << "the controller recorded less than a second";
  const auto device = [&](std::size_t first, std::size_t i) {
    DeviceSample d;
    d.stamp = c[first + 1][i];
    d.x[0] = c[first + 2][i];
    d.v[0] = c[first + 3][i];
    d.force[0] = c[first + 4][i];
    d.has_command = c[first + 5][i] > 0.5;
    d.command_seq = static_cast<std::uint64_t>(c[first + 6][i]);
    d.command_sent_at = c[first + 7][i];
    d.command_applied_at = c[first + 8][i];
    return d;
  };
  const std::size_t kMaster = 14, kSlave = 23;  // where each device's fields start in names
  Controller ctl(
      test::controller_params(test::paper_deployment({"controller.record_inputs=true"})));
  long stepped = 0;
  double worst_u = 0.0, worst_theta = 0.0;
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    if (!std::isnan(c[4][i])) ctl.suspend(c[4][i]);
    if (c[3][i] > 0.5) continue;  // frozen: the component did not step
    const DeviceSample m = device(kMaster, i), s = device(kSlave, i);
    const ControllerInputs in{c[kMaster][i] > 0.5 ? &m : nullptr, c[kSlave][i] > 0.5 ? &s : nullptr,
                              c[2][i] > 0.5};
    const ControllerOutput out = ctl.step(std::lround(c[0][i]), in);
    ++stepped;
    if (c[1][i] < 0.5) {  // in safe mode the component sends no force
      worst_u = std::max({worst_u, std::abs(out.command.f_cs[0] - c[5][i]),
                          std::abs(out.command.f_cm[0] - c[6][i])});
    }
    for (int j = 0; j < 7; ++j) {
      worst_theta = std::max(worst_theta, std::abs(out.telemetry.theta(j) - c[7 + j][i]));
    }
  }
  EXPECT_LE(worst_u, 1e-12) << "worst |f_c(replay) - f_c(run)| [N]; " << *diag_;
  EXPECT_LE(worst_theta, 1e-12) << "worst |theta(replay) - theta(run)|; " << *diag_;
  // That it replayed nearly the whole run is the machine's timing: a run that was late
  // diverges and stops early, and frozen ticks are not stepped.
  TETHER_SKIP_IF_OVERLOADED(*summary_);
  EXPECT_GT(c[0].size(), 40000u);
  EXPECT_GT(stepped, 39000) << *diag_;
}

TEST_F(PaperRun, StaysBoundedAndTracks) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  TETHER_SKIP_IF_OVERLOADED(*summary_);
  EXPECT_NE(summary_->find("\"diverged\": false"), std::string::npos) << *diag_;
  EXPECT_GT(json_number(*summary_, "contact_samples"), 15000) << *diag_;
  if (episodes_ > 0) {
    // A safe episode (a producer stalled past the input-age bound: the devices held, the
    // controller froze) makes a different run than the paper's undisturbed loop, which the
    // bounds below describe. Then what must hold is recovery: bounded, and tracking within
    // the soak's bound for its hour of faults.
    EXPECT_LE(json_number(*summary_, "rms_xm_minus_xs_m"), 0.02) << *diag_;
    return;
  }
  // Undisturbed, it is the paper's result: the simulator's figures for the same deployment
  // (0.0022 m, 0.030 N), within what timing alone can add. Runs agree with the simulator to
  // about 25 µm on x_m and 0.002 N RMS on f_e (docs/results/paper-scenario.md): 1 mm of RMS
  // tracking is 40 times that, and 0.05 N is the paper's own contact-force bound, the one
  // AgreesWithTheLockstepSimulator holds f_e to.
  const runtime::Deployment d = test::paper_deployment();  // the executor keeps a reference
  runtime::LockstepExecutor exec(d);
  const runtime::SimResult sim = exec.run();
  ASSERT_FALSE(sim.diverged);
  EXPECT_LE(json_number(*summary_, "rms_xm_minus_xs_m"), sim.metrics.xm_minus_xs.rms() + 1e-3)
      << "simulator " << sim.metrics.xm_minus_xs.rms() << "; " << *diag_;
  EXPECT_LE(json_number(*summary_, "rms_fh_minus_fe_contact_n"),
            sim.metrics.fh_minus_fe.rms() + 0.05)
      << "simulator " << sim.metrics.fh_minus_fe.rms() << "; " << *diag_;
}

TEST_F(PaperRun, MeasuredMIsTheImposedMOfTheSampleUsedWithinOneMillisecond) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  TETHER_SKIP_IF_OVERLOADED(*summary_);
  // The relay imposes tau1 on every command, so the command acting when the sample was taken
  // at p was generated at c(p) = p - tau1(p): that is the m the controller should measure
  // from the echoed stamps, on its own clock (half a period behind the devices').
  const auto m = test::csv_column(recording(), "m");
  const auto p = test::csv_column(recording(), "sample_stamp");
  const auto active = test::csv_column(recording(), "active");
  ASSERT_EQ(m.size(), p.size());
  auto rt = std::make_shared<model::CosineDelay>(0.1, 0.1, 20.0, 0.0);
  const model::KnownDelay imposed(std::make_shared<model::ScaledDelay>(rt, 0.5),
                                  std::make_shared<model::ScaledDelay>(rt, 0.5));
  const double phase = 0.5e-3;
  long n = 0, within = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (active[i] < 0.5) continue;
    const double err = std::abs(m[i] + phase - imposed.c(p[i]));
    worst = std::max(worst, err);
    ++n;
    if (err <= 1e-3) ++within;
  }
  ASSERT_GT(n, 39000);
  EXPECT_GE(static_cast<double>(within) / static_cast<double>(n), 0.999)
      << within << " of " << n << " within 1 ms; worst " << worst * 1e3 << " ms";
}

// Each component of the loop missed its inputs' deadline on at most 0.1 % of its samples.
void expect_misses_below_one_per_mille(const std::string& summary) {
  for (const char* c : {"master", "slave", "controller", "relay"}) {
    const double misses = json_number(summary, "deadline_misses", c);
    const double samples = json_number(summary, "samples_in", c);
    EXPECT_LE(misses, 0.001 * samples) << c << ": " << misses << " misses in " << samples;
  }
}

TEST_F(PaperRun, DeadlineMissesStayBelowOnePerMilleOfSamples) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  TETHER_SKIP_IF_OVERLOADED(*summary_);
  expect_misses_below_one_per_mille(*summary_);
}

TEST_F(PaperRun, AgreesWithTheLockstepSimulator) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  TETHER_SKIP_IF_OVERLOADED(*summary_);
  // The same deployment in the lockstep simulator.
  std::vector<double> sim_xm, sim_fe;
  const runtime::Deployment d = test::paper_deployment();
  runtime::LockstepExecutor exec(d);
  exec.run([&](const runtime::RecordRow& r) {
    sim_xm.push_back(r.get("x_m"));
    sim_fe.push_back(r.get("f_e"));
  });
  const auto xm = test::csv_column(recording(), "x_m");
  const auto fe = test::csv_column(recording(), "f_e");
  ASSERT_EQ(xm.size(), sim_xm.size());
  double dx = 0.0, df = 0.0, df_sq = 0.0;
  for (std::size_t i = 0; i < xm.size(); ++i) {
    dx = std::max(dx, std::abs(xm[i] - sim_xm[i]));
    df = std::max(df, std::abs(fe[i] - sim_fe[i]));
    df_sq += (fe[i] - sim_fe[i]) * (fe[i] - sim_fe[i]);
  }
  const double df_rms = std::sqrt(df_sq / static_cast<double>(xm.size()));
  // Tolerance: the runtimes differ only in timing. The controller ticks half a period after
  // the devices, where the simulator has no phase; the round trip is 0.5 ms where the profile
  // is below that base; and now and then a scheduling stall makes a sample late or puts a
  // side in safe mode for a few ms. All of that is well inside the ±3 ms of delay error the
  // Table I gains tolerate without changing the response (docs/design/controller-math.md,
  // "The reference implementation"). So: the
  // master's trajectory agrees to 2 mm at every tick (the tracking error itself reaches
  // 11 mm); f_e, stiff at 1000 N/m, agrees to the same 2 mm worth (2 N) at every tick, and
  // to the paper's contact-force bound (0.05 N) in RMS. Typical runs: 25 µm, 0.03 N, 0.002 N.
  // A run with a safe episode is another run than the simulator's (see StaysBoundedAndTracks):
  // the comparison needs an undisturbed one.
  if (episodes_ > 0) GTEST_SKIP() << "the run had safe episodes: " << *diag_;
  EXPECT_LE(dx, 2e-3) << "max |x_m(run) - x_m(sim)|; " << *diag_;
  EXPECT_LE(df, 2.0) << "max |f_e(run) - f_e(sim)|; " << *diag_;
  EXPECT_LE(df_rms, 0.05) << "RMS |f_e(run) - f_e(sim)|; " << *diag_;
}

class ConstantDelayRun : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(ConstantDelayRun, DivergesAsInTheSimulatorAndTheRunStopsItself) {
  const fs::path dir = temp_dir(std::string("diverge-") + std::to_string(GetParam().second));
  const std::int64_t start = test::monotonic_ns();
  test::Tether run({"run", test::source_path(std::string("deployment/") + GetParam().first),
                    "--quiet", "--out", (dir / "run").string(), "--set",
                    "dds.domain=" + std::to_string(GetParam().second)});
  ASSERT_EQ(run.wait_exit(60), 0) << run.output();
  const double wall = static_cast<double>(test::monotonic_ns() - start) * 1e-9;
  const std::string summary = test::read_text((dir / "run/summary.json").string());
  EXPECT_NE(summary.find("\"diverged\": true"), std::string::npos) << summary;
  EXPECT_LT(json_number(summary, "diverged_at_s"), 10.0);
  EXPECT_LT(wall, 20.0) << "the run stopped itself instead of running its 40 s";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    PaperFigs4To6, ConstantDelayRun,
    ::testing::Values(std::make_pair("paper-constant-delay-20ms.yaml", kDomainDiverge),
                      std::make_pair("paper-constant-delay-100ms.yaml", kDomainDiverge + 1),
                      std::make_pair("paper-constant-delay-200ms.yaml", kDomainDiverge + 2)));

constexpr int kDomainSixAxes = 56;

// Six axes: every sample carries all six, at 1 kHz on two cores. 26 s: free motion and the
// first two faces' contacts, under the paper's delay.
TEST(SixAxisRun, SixAxesRunAt1kHzWithFewerDeadlineMissesThanOnePerMille) {
  const fs::path dir = temp_dir("six-axes");
  test::Tether run({"run", std::string(TETHER_SOURCE_DIR) + "/deployment/six-axis-box.yaml",
                    "--quiet", "--out", (dir / "run").string(), "--set", "duration_s=26", "--set",
                    "dds.domain=" + std::to_string(kDomainSixAxes)});
  ASSERT_EQ(run.wait_exit(120), 0) << run.output();
  const std::string summary = test::read_text((dir / "run/summary.json").string());
  EXPECT_EQ(json_number(summary, "axes"), 6.0);
  const auto x5 = test::csv_column((dir / "run/recording.csv").string(), "x_s.5");
  ASSERT_FALSE(x5.empty()) << "the recording has no column of axis 5";
  // The rest needs a machine that kept 1 kHz: a loop woken late diverges and stops early, and
  // a component that reached its loop late records from that tick on.
  TETHER_SKIP_IF_OVERLOADED(summary);
  EXPECT_NE(summary.find("\"diverged\": false"), std::string::npos) << summary;
  // Every axis recorded, from every tick the merge has.
  EXPECT_EQ(x5.size(), 26001u);
  EXPECT_TRUE(std::all_of(x5.begin(), x5.end(), [](double x) { return x < 0.0; }))
      << "axis 5 stays inside its limits";
  expect_misses_below_one_per_mille(summary);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tether
