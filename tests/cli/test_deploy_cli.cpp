// `tether deploy` and `tether launch` with bad input: a clear error naming the file, the line
// and the host, exit code 2, no runner started, no run folder. (Failures that need hosts,
// such as a runner that fails, are in tests/integration/test_deploy.cpp.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/process.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

class DeployCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("tether-deploycli-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // two-hosts.yaml with one replacement, in the test's folder.
  std::string variant(const std::string& from, const std::string& to) {
    std::ifstream in(std::string(TETHER_SOURCE_DIR) + "/deployment/two-hosts.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const std::string f = (dir_ / "bad.yaml").string();
    std::ofstream(f) << text;
    return f;
  }

  void expect_rejected(std::vector<std::string> args, const std::string& fragment) {
    const std::string out = (dir_ / "run").string();
    args.push_back("--out");
    args.push_back(out);
    test::Tether t(args);
    EXPECT_EQ(t.wait_exit(30), 2) << t.output();
    EXPECT_NE(t.output().find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n"
                                                            << t.output();
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(test::children_matching(t.pid(), "").empty());
  }
  fs::path dir_;
};

TEST_F(DeployCli, AComponentOnAnUndeclaredHostIsNamedWithItsLine) {
  const std::string f = variant("slave: {host: lab,", "slave: {host: mars,");
  expect_rejected({"deploy", f},
                  f + ":49: slave.host: 'mars' is not a declared host (hosts: ops, lab)");
}

TEST_F(DeployCli, TwoHostsWithTheSameAddressAreNamed) {
  const std::string f = variant("address: 10.231.0.2", "address: 10.231.0.1");
  expect_rejected({"deploy", f},
                  f + ":22: hosts.lab.address: '10.231.0.1' is also the address of host 'ops'");
}

TEST_F(DeployCli, DeployNeedsHosts) {
  expect_rejected({"deploy", std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml"},
                  "deploy needs hosts: (for one machine use `tether run`)");
}

TEST_F(DeployCli, LaunchOnAnUndeclaredHostIsNamed) {
  expect_rejected(
      {"launch", std::string(TETHER_SOURCE_DIR) + "/deployment/two-hosts.yaml", "--host", "mars"},
      "--host mars: not a declared host (hosts: ops, lab)");
}

TEST_F(DeployCli, LaunchWhereTheInterfaceDoesNotExistNamesFileLineAndHost) {
  const std::string f = variant("    interface: eth0\n    runner: ip netns exec tether-h2",
                                "    interface: nosuch0\n    runner: ip netns exec tether-h2");
  expect_rejected({"launch", f, "--host", "lab", "--set",
                   "dds.qos_file=" + std::string(TETHER_SOURCE_DIR) + "/qos/tether.xml"},
                  f + ":23: hosts.lab.interface: 'nosuch0' does not exist on host 'lab'");
}

}  // namespace
}  // namespace tether
