// `tether soak` with bad input: a clear error naming the file, line and key, exit code 2,
// nothing started, no soak folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/process.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

class SoakCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("tether-soakcli-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A spec on the soak deployment (domain 210), with `body` after its header.
  std::string spec(const std::string& body) {
    const std::string f = (dir_ / "spec.yaml").string();
    std::ofstream(f) << "deployment: " << TETHER_SOURCE_DIR << "/deployment/soak.yaml\n"
                     << "duration_s: 30\nset: [\"dds.domain=210\"]\n"
                     << body;
    return f;
  }

  void expect_rejected(const std::string& file, const std::vector<std::string>& extra,
                       const std::string& fragment) {
    const std::string out = (dir_ / "soak").string();
    std::vector<std::string> args = {"soak", file, "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    test::Tether run(args);
    const std::int64_t start = test::monotonic_ns();
    EXPECT_EQ(run.wait_exit(30), 2) << run.output();
    EXPECT_NE(run.output().find(fragment), std::string::npos)
        << "expected '" << fragment << "' in:\n"
        << run.output();
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(test::children_matching(run.pid(), "component").empty());
    EXPECT_LT(static_cast<double>(test::monotonic_ns() - start) * 1e-9, 5.0);
  }
  fs::path dir_;
};

TEST_F(SoakCli, UnknownConstraintIsNamedWithItsLine) {
  const std::string f = spec("constraints:\n  input_age_p99_ms: 5\n  latency_p99_ms: 3\n");
  expect_rejected(f, {}, f + ":6: constraints.latency_p99_ms: unknown key");
}

TEST_F(SoakCli, FaultAfterTheEndOfTheRunIsRejected) {
  const std::string f = spec(
      "constraints: {}\nfaults:\n  - {at: 5, kind: loss, duration: 1, probability: 0.1}\n"
      "  - {at: 29, kind: blackout, duration: 2}\n");
  expect_rejected(
      f, {}, f + ":7: faults[1].at: the fault (29 s to 31 s) ends after the end of the run (30 s)");
  // The same through --duration: the spec's faults no longer fit.
  const std::string ci = std::string(TETHER_SOURCE_DIR) + "/tests/soak/ci.yaml";
  expect_rejected(ci, {"--duration", "10"}, "ends after the end of the run (10 s)");
  const std::string k =
      spec("constraints: {}\nfaults:\n  - {at: 31, kind: kill, component: slave}\n");
  expect_rejected(k, {}, "faults[0].at: the fault (31 s to 31 s) ends after the end of the run");
}

TEST_F(SoakCli, ALockstepDeploymentIsRefused) {
  const std::string f = (dir_ / "spec.yaml").string();
  std::ofstream(f) << "deployment: " << TETHER_SOURCE_DIR << "/deployment/soak.yaml\n"
                   << "duration_s: 30\nset: [\"dds.domain=210\", \"lockstep=true\"]\n"
                   << "constraints: {}\n";
  expect_rejected(f, {}, "soak.yaml: lockstep: a soak runs in real time");
}

TEST_F(SoakCli, FaultOnUnknownComponentIsRejected) {
  const std::string f =
      spec("constraints: {}\nfaults:\n  - {at: 5, kind: kill, component: slav}\n");
  expect_rejected(f, {}, f + ":6: faults[0].component: unknown component 'slav'");
  const std::string m = spec(
      "constraints: {}\nfaults:\n  - {at: 5, kind: loss, duration: 1, probability: 0.1, "
      "component: master}\n");
  expect_rejected(m, {}, "faults[0].component: a loss fault is the relay's (got 'master')");
}

TEST_F(SoakCli, UnknownFaultKindListsTheKinds) {
  const std::string f = spec("constraints: {}\nfaults:\n  - {at: 5, kind: jitter, duration: 1}\n");
  expect_rejected(f, {},
                  "faults[0].kind: must be one of loss, burst_loss, duplicate, reorder, "
                  "spike, fast_fall, blackout, kill, mute (got 'jitter')");
}

TEST_F(SoakCli, BadValuesAndOverridesAreNamed) {
  const std::string f = spec("constraints:\n  cpu_cores: -1\n");
  expect_rejected(f, {}, f + ":5: constraints.cpu_cores: must be >= 0 (got -1)");
  const std::string ok = spec("constraints: {input_age_p99_ms: 5}\n");
  expect_rejected(ok, {"--set", "constraints.input_age_p99=4"},
                  "--set constraints.input_age_p99: constraints.input_age_p99: unknown key");
  expect_rejected((dir_ / "missing.yaml").string(), {}, "missing.yaml: cannot open soak spec");
  // A bad deployment key is the deployment's error, reported before anything starts.
  const std::string dep = spec("constraints: {}\n");
  expect_rejected(dep, {"--set", "set=[\"controller.lambda=x\"]"}, "controller.lambda");
}

}  // namespace
}  // namespace tether
