// A secured run starts every member again when a discovery did not complete (Fast DDS 2.9
// now and then never authenticates a pair of participants under load). The members here are
// shell scripts that speak the launch protocol: one fails its discovery on chosen attempts,
// the other is always ready. Each appends a line to a file per start, so the test counts the
// starts.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "../support/paper.h"
#include "runtime/launch/child_process.h"
#include "runtime/launch/component_members.h"
#include "runtime/launch/deploy.h"
#include "runtime/launch/host_members.h"
#include "runtime/launch/protocol.h"
#include "runtime/launch/run_lifecycle.h"

namespace tether::launch {
namespace {

namespace fs = std::filesystem;

class DiscoveryAttempts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tether-discovery-attempts-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A member that says `first` on its first `fails` starts and READY afterwards, then waits
  // for its stdin to close (a STOP). `on_first` runs at its first start, before anything else.
  std::unique_ptr<ChildProcess> member(const std::string& name, int fails, const std::string& first,
                                       const std::string& on_first = "true") {
    const std::string starts = (dir_ / (name + ".starts")).string();
    const std::string ready = protocol::format(protocol::ready());
    const std::string script = "echo x >> " + starts + "; n=$(wc -l < " + starts +
                               "); if [ $n -eq 1 ]; then " + on_first + "; fi; if [ $n -le " +
                               std::to_string(fails) + " ]; then echo '" + first +
                               "'; exit 1; fi; echo " + ready + "; cat > /dev/null";
    return std::make_unique<ChildProcess>(name, std::vector<std::string>{"/bin/sh", "-c", script},
                                          (dir_ / (name + ".log")).string());
  }
  // A FIFO the second member writes once it started and the first reads before it fails:
  // the failure then finds the other member running (a blocking open, no polling).
  std::string fifo() const {
    const std::string f = (dir_ / "started").string();
    EXPECT_EQ(::mkfifo(f.c_str(), 0600), 0);
    return f;
  }
  int starts(const std::string& name) const {
    std::ifstream in(dir_ / (name + ".starts"));
    int n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
  }
  LifecyclePolicy policy(int attempts) const {
    LifecyclePolicy p;
    p.run_name = "test";
    p.ready_bound_s = 10.0;  // far above a shell's start: only a missing READY reaches it
    p.refused_grace_s = 2.0;
    p.discovery_attempts = attempts;
    return p;
  }

  const std::string discovery_failed =
      protocol::format(protocol::failed(protocol::kDiscoveryIncomplete));
  fs::path dir_;
  LogTail tail_;
  ComponentKind kind_{nullptr};
};

TEST_F(DiscoveryAttempts, EveryMemberStartsAgainAfterADiscoveryThatDidNotComplete) {
  Lifecycle run(kind_, policy(2), tail_, nullptr, nullptr);
  const std::string started = fifo();
  run.add(member("slave", 1, discovery_failed, "read go < " + started));
  run.add(member("master", 0, "", "echo go > " + started));
  ASSERT_TRUE(run.start()) << (run.failures().empty() ? "" : run.failures().front());
  EXPECT_EQ(starts("slave"), 2);
  EXPECT_EQ(starts("master"), 2) << "the members that were ready start afresh too";
  for (const Member& m : run.members()) {
    EXPECT_TRUE(m.ready) << m.name();
    EXPECT_EQ(m.process->restarts, 0) << m.name() << ": a new attempt is not a restart";
  }
}

TEST_F(DiscoveryAttempts, GivesUpAfterTheLastAttempt) {
  Lifecycle run(kind_, policy(3), tail_, nullptr, nullptr);
  run.add(member("slave", 5, discovery_failed));
  run.add(member("master", 0, ""));
  EXPECT_FALSE(run.start());
  EXPECT_EQ(starts("slave"), 3);
  ASSERT_EQ(run.failures().size(), 1u);
  EXPECT_EQ(run.failures().front(), "slave: " + discovery_failed);
}

TEST_F(DiscoveryAttempts, AnyOtherFailureIsNotTriedAgain) {
  Lifecycle run(kind_, policy(2), tail_, nullptr, nullptr);
  const std::string started = fifo();
  run.add(member("slave", 1, protocol::format(protocol::failed("config")), "read go < " + started));
  run.add(member("master", 0, "", "echo go > " + started));
  EXPECT_FALSE(run.start());
  EXPECT_EQ(starts("slave"), 1);
  EXPECT_EQ(starts("master"), 1);
}

// A member that exits without saying FAILED (a crash) is the failure, and not a discovery:
// nothing starts again.
TEST_F(DiscoveryAttempts, AMemberThatExitsWithoutAFailureIsNotTriedAgain) {
  Lifecycle run(kind_, policy(2), tail_, nullptr, nullptr);
  const std::string started = fifo();
  run.add(member("slave", 1, "not the protocol", "read go < " + started));
  run.add(member("master", 0, "", "echo go > " + started));
  EXPECT_FALSE(run.start());
  EXPECT_EQ(starts("slave"), 1);
  EXPECT_EQ(starts("master"), 1);
  ASSERT_FALSE(run.failures().empty());
  EXPECT_NE(run.failures().front().find("slave"), std::string::npos) << run.failures().front();
}

TEST_F(DiscoveryAttempts, OneAttemptIsTheDefault) {
  Lifecycle run(kind_, policy(LifecyclePolicy{}.discovery_attempts), tail_, nullptr, nullptr);
  run.add(member("slave", 1, discovery_failed));
  EXPECT_FALSE(run.start());
  EXPECT_EQ(starts("slave"), 1);
}

// The attempts come from dds.security.discovery_attempts (3 by default), only with security
// on, and only where the whole run can start again: `run` and `launch`, or deploy's hosts,
// not the components of one host under deploy.
TEST(DiscoveryAttemptsPolicy, FromTheSecurityKeyWhereTheWholeRunStartsAgain) {
  const runtime::Deployment plain = test::paper_deployment();
  const runtime::Deployment secured = test::paper_deployment({"dds.security.dir=/tmp/keys"});
  const runtime::Deployment four =
      test::paper_deployment({"dds.security.dir=/tmp/keys", "dds.security.discovery_attempts=4"});
  LaunchOptions run;
  LaunchOptions host_under_deploy;
  host_under_deploy.host = "lab";
  EXPECT_EQ(component_policy(plain, run).discovery_attempts, 1);
  EXPECT_EQ(component_policy(secured, run).discovery_attempts, 3);
  EXPECT_EQ(component_policy(four, run).discovery_attempts, 4);
  EXPECT_EQ(component_policy(four, host_under_deploy).discovery_attempts, 1);
  EXPECT_EQ(host_policy(plain, DeployOptions{}).discovery_attempts, 1);
  EXPECT_EQ(host_policy(four, DeployOptions{}).discovery_attempts, 4);
}

TEST(DiscoveryAttemptsPolicy, TheKeyIsValidatedOnLoad) {
  for (const char* bad : {"0", "6", "1.5", ".nan"}) {
    try {
      test::paper_deployment(
          {"dds.security.dir=/tmp/keys", std::string("dds.security.discovery_attempts=") + bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const runtime::DeploymentError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("discovery_attempts"), std::string::npos) << what;
      EXPECT_NE(what.find("paper.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(bad), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace tether::launch
