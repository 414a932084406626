// `tether run` with bad input: a clear error naming the file and key, exit code 2, no
// process started, no run folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/process.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

class RunCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("tether-runcli-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void expect_rejected(const std::vector<std::string>& extra, const std::string& fragment,
                       const std::string& file = std::string(TETHER_SOURCE_DIR) +
                                                 "/deployment/paper.yaml") {
    const std::string out = (dir_ / "run").string();
    std::vector<std::string> args = {"run", file, "--out", out, "--set", "dds.domain=90"};
    args.insert(args.end(), extra.begin(), extra.end());
    test::Tether run(args);
    const std::int64_t start = test::monotonic_ns();
    EXPECT_EQ(run.wait_exit(30), 2) << run.output();
    EXPECT_NE(run.output().find(fragment), std::string::npos)
        << "expected '" << fragment << "' in:\n"
        << run.output();
    EXPECT_FALSE(fs::exists(out));
    // It was refused before anything started: no child ever existed, and it was quick.
    EXPECT_TRUE(test::children_matching(run.pid(), "component").empty());
    EXPECT_LT(static_cast<double>(test::monotonic_ns() - start) * 1e-9, 5.0);
  }
  fs::path dir_;
};

TEST_F(RunCli, UnknownParticipantProfileIsNamed) {
  expect_rejected({"--set", "dds.participant_profile=nope"},
                  "paper.yaml: --set: dds.participant_profile: ");
  expect_rejected({"--set", "dds.participant_profile=nope"}, "no such participant profile 'nope'");
}

TEST_F(RunCli, MissingProfileFileIsNamed) {
  expect_rejected({"--set", "dds.qos_file=/nonexistent/qos.xml"},
                  "dds.qos_file: /nonexistent/qos.xml: QoS profile file not found");
}

TEST_F(RunCli, UnknownDataWriterProfileIsNamed) {
  expect_rejected({"--set", "dds.periodic_profile=fast"}, "dds.periodic_profile: ");
}

TEST_F(RunCli, TablesThatWouldNotFitInTheSpoolAreRefusedBeforeAnythingStarts) {
  // 2 10^8 ticks: the controller's table alone would be 66 GB, more than any /dev/shm here.
  expect_rejected({"--set", "duration_s=200000"},
                  "paper.yaml: duration_s: the components record every tick, and their tables "
                  "would take ");
}

TEST_F(RunCli, LockstepWithAnUnknownProfileOrWithRestartIsRefused) {
  expect_rejected({"--lockstep", "--set", "dds.lockstep_profile=nope"}, "dds.lockstep_profile: ");
  expect_rejected({"--lockstep", "--set", "dds.lockstep_profile=nope"},
                  "no data_writer profile 'nope'");
  expect_rejected({"--lockstep", "--restart"},
                  "--restart: a lockstep run cannot restart a component");
  // The deployment key is the same switch.
  expect_rejected({"--restart", "--set", "lockstep=true"},
                  "--restart: a lockstep run cannot restart a component");
}

TEST_F(RunCli, MismatchedTopicTypesAreRejected) {
  expect_rejected({"--set", "dds.topics={command: tether/master_state}"},
                  "dds.topics.command: mismatched topic types: dds.topics.master_state is also "
                  "'tether/master_state' (DeviceState vs Command)");
}

TEST_F(RunCli, ZeroOrNegativeRateIsRejected) {
  expect_rejected({"--set", "period_s=0"}, "period_s: must be > 0 (got 0)");
  expect_rejected({"--set", "period_s=-0.001"}, "period_s: must be > 0 (got -0.001)");
}

TEST_F(RunCli, MissingDurationIsRejected) {
  std::ifstream in(std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("duration_s: 40\n"), 15, "");
  const std::string f = (dir_ / "no-duration.yaml").string();
  std::ofstream(f) << text;
  expect_rejected({}, ": duration_s: is required", f);
  expect_rejected({}, f + ":", f);
}

}  // namespace
}  // namespace tether
