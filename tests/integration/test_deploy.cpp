// `tether deploy` across hosts that are network namespaces of this machine (the testbed of
// tools/netns-testbed.sh, with a prefix of its own), through the runner `ip netns exec`.
// Traffic between hosts crosses veth pairs and a bridge; the profiles are UDP only, since
// /dev/shm is shared between namespaces. Every test tears its namespaces down, also when it
// fails; where namespaces cannot be made (not root), the tests skip and say why.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "support/process.h"
#include "support/summary.h"

namespace tether {
namespace {
namespace fs = std::filesystem;
using test::json_number;
using test::json_string;

const std::string kPrefix = "ttdeploy";

std::string source(const std::string& rel) {
  return std::string(TETHER_SOURCE_DIR) + "/" + rel;
}

int sh(const std::string& cmd) {
  return std::system((cmd + " >/dev/null 2>&1").c_str());
}

std::string capture(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[512];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// Why namespaces cannot be made here, or "" when they can.
std::string netns_unavailable() {
  if (sh("command -v ip") != 0) return "iproute2's `ip` is not installed";
  if (geteuid() != 0) return "creating network namespaces needs root";
  if (sh("ip netns add " + kPrefix + "-probe") != 0) return "`ip netns add` failed here";
  sh("ip netns del " + kPrefix + "-probe");
  return "";
}

// N hosts; removed in the destructor whatever happened.
class Testbed {
 public:
  Testbed(int hosts, bool block_multicast) : n_(hosts) {
    ok_ = sh("TETHER_NETNS_PREFIX=" + kPrefix + " " + source("tools/netns-testbed.sh") + " up " +
             std::to_string(n_) + (block_multicast ? " --block-multicast" : "")) == 0;
  }
  ~Testbed() {
    sh("TETHER_NETNS_PREFIX=" + kPrefix + " " + source("tools/netns-testbed.sh") + " down " +
       std::to_string(n_));
  }
  bool ok() const { return ok_; }
  static std::string ns(int i) { return kPrefix + "-h" + std::to_string(i); }
  // Processes still running in any of its namespaces.
  std::string leftovers() const {
    std::string all;
    for (int i = 1; i <= n_; ++i) all += capture("ip netns pids " + ns(i));
    return all;
  }
  // The kernel's name of a host's network namespace, as a process inside it sees it.
  static std::string netns_id(int i) {
    struct stat st {};
    if (stat(("/run/netns/" + ns(i)).c_str(), &st) != 0) return "?";
    return "net:[" + std::to_string(st.st_ino) + "]";
  }
  static std::uint64_t bridge_bytes(int port) {
    return std::stoull("0" + capture("ip netns exec " + kPrefix + "-br cat /sys/class/net/p" +
                                     std::to_string(port) + "/statistics/rx_bytes"));
  }

 private:
  int n_;
  bool ok_ = false;
};

fs::path temp_dir(const std::string& name) {
  fs::path p =
      fs::path(::testing::TempDir()) / ("tether-deploy-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::vector<std::string> runners(const std::vector<std::string>& hosts) {
  std::vector<std::string> sets;
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    sets.push_back("--set");
    sets.push_back("hosts." + hosts[i] + ".runner=ip netns exec " + Testbed::ns(int(i) + 1));
  }
  return sets;
}

struct Deployed {
  int exit_code = -1;
  std::string output, summary;
  fs::path folder;
};

Deployed deploy(const std::string& file, const std::vector<std::string>& hosts,
                const std::vector<std::string>& sets, const fs::path& dir, double bound_s) {
  std::vector<std::string> args = {"deploy", source("deployment/" + file), "--quiet", "--out",
                                   (dir / "run").string()};
  for (const auto& s : runners(hosts)) args.push_back(s);
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  test::Tether t(args);
  Deployed r;
  r.exit_code = t.wait_exit(bound_s);
  r.output = t.output();
  r.folder = dir / "run";
  r.summary = test::read_text((r.folder / "summary.json").string());
  // Nothing of it outlives it: no child of the deploying process is left.
  EXPECT_TRUE(test::children_matching(t.pid(), "").empty()) << r.output;
  return r;
}

#define SKIP_WITHOUT_NETNS()                     \
  do {                                           \
    const std::string why = netns_unavailable(); \
    if (!why.empty()) GTEST_SKIP() << why;       \
  } while (0)

const std::vector<std::string> kTwo = {"ops", "lab"};
const std::vector<std::string> kThree = {"station", "control", "site"};

TEST(Deploy, TwoHostsMulticastEachComponentInItsNamespaceTrafficOnTheVethAndTracking) {
  SKIP_WITHOUT_NETNS();
  Testbed bed(2, false);
  ASSERT_TRUE(bed.ok());
  const fs::path dir = temp_dir("two");
  const std::uint64_t before = Testbed::bridge_bytes(1) + Testbed::bridge_bytes(2);
  const Deployed r = deploy("two-hosts.yaml", kTwo, {"duration_s=8"}, dir, 90);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::uint64_t crossed = Testbed::bridge_bytes(1) + Testbed::bridge_bytes(2) - before;
  EXPECT_EQ(bed.leftovers(), "");

  EXPECT_NE(r.summary.find("\"mode\": \"deploy\""), std::string::npos) << r.summary;
  EXPECT_NE(r.summary.find("\"failed\": false"), std::string::npos) << r.summary;
  EXPECT_EQ(json_string(r.summary, "discovery"), "multicast");
  for (const char* c : {"operator", "master", "controller"}) {
    EXPECT_EQ(json_string(r.summary, "netns", c), Testbed::netns_id(1)) << c;
    EXPECT_EQ(json_string(r.summary, "address", c), "10.231.0.1") << c;
    EXPECT_EQ(json_string(r.summary, "host", c), "ops") << c;
  }
  for (const char* c : {"relay", "slave", "environment"}) {
    EXPECT_EQ(json_string(r.summary, "netns", c), Testbed::netns_id(2)) << c;
    EXPECT_EQ(json_string(r.summary, "host", c), "lab") << c;
  }
  EXPECT_NE(Testbed::netns_id(1), Testbed::netns_id(2));
  // Commands and measurements at 1 kHz each way: megabytes through the bridge, and each
  // host's own interface counters (from its part of the run folder) agree.
  EXPECT_GT(crossed, 2'000'000u);
  EXPECT_GT(json_number(r.summary, "interface_tx_bytes", "ops"), 1e6);
  EXPECT_GT(json_number(r.summary, "interface_tx_bytes", "lab"), 1e6);

  // Tracks as the same deployment does in the lockstep simulator, if the machine kept 1 kHz.
  TETHER_SKIP_IF_OVERLOADED(r.summary);
  test::Tether sim({"sim", source("deployment/two-hosts.yaml"), "--quiet", "--out",
                    (dir / "sim").string(), "--set", "duration_s=8"});
  ASSERT_EQ(sim.wait_exit(60), 0) << sim.output();
  const std::string s = test::read_text((dir / "sim/summary.json").string());
  const double rms = json_number(r.summary, "rms_xm_minus_xs_m");
  const double rms_sim = json_number(s, "rms_xm_minus_xs_m");
  EXPECT_NE(r.summary.find("\"diverged\": false"), std::string::npos);
  EXPECT_LT(rms, 1.5 * rms_sim + 2e-4) << "deploy " << rms << " m, sim " << rms_sim << " m";
  EXPECT_LT(json_number(r.summary, "max_xm_minus_xs_m"),
            json_number(s, "max_xm_minus_xs_m") + 2e-3);

  // One clock on this machine: the offset estimated between the hosts is zero within its
  // stated uncertainty (plus the 50 us a stamp can be off under load).
  const double off = json_number(r.summary, "offset_ms", "ops");
  const double unc = json_number(r.summary, "uncertainty_ms", "ops");
  EXPECT_LE(std::fabs(off), unc + 0.05) << off << " +/- " << unc;
  EXPECT_NE(r.summary.find("\"one_way\": true"), std::string::npos);
  // The folder has one recording and each host's part.
  EXPECT_TRUE(fs::exists(r.folder / "recording.csv"));
  EXPECT_TRUE(fs::exists(r.folder / "hosts/ops/host.json"));
  EXPECT_TRUE(fs::exists(r.folder / "hosts/lab/logs/relay.log"));
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(Deploy, TwoHostsWithInitialPeers) {
  SKIP_WITHOUT_NETNS();
  Testbed bed(2, false);
  ASSERT_TRUE(bed.ok());
  const Deployed r = deploy("two-hosts.yaml", kTwo, {"duration_s=3", "discovery.mode=peers"},
                            temp_dir("peers"), 60);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(json_string(r.summary, "discovery"), "peers");
  EXPECT_EQ(bed.leftovers(), "");
  if (!HasFailure()) fs::remove_all(r.folder.parent_path());
  // Bounded if the machine kept 1 kHz (the paper's loop diverges on one that did not).
  TETHER_SKIP_IF_OVERLOADED(r.summary);
  EXPECT_NE(r.summary.find("\"diverged\": false"), std::string::npos) << r.summary;
}

// `lockstep: true` across two hosts (each its own network namespace): each component steps a
// tick once its inputs for it came over the veth, and the recording is the simulator's byte
// for byte, as on one host (integration.LockstepRun).
TEST(Deploy, TwoHostsInLockstepRecordWhatTheSimulatorRecords) {
  SKIP_WITHOUT_NETNS();
  Testbed bed(2, false);
  ASSERT_TRUE(bed.ok());
  const fs::path dir = temp_dir("lockstep");
  // No clock: 240 s bounds a 3 s run that takes seconds here (a lost peer fails in 10 s).
  const Deployed r = deploy("two-hosts.yaml", kTwo, {"duration_s=3", "lockstep=true"}, dir, 240);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(bed.leftovers(), "");
  test::Tether sim({"sim", source("deployment/two-hosts.yaml"), "--quiet", "--out",
                    (dir / "sim").string(), "--set", "duration_s=3"});
  ASSERT_EQ(sim.wait_exit(60), 0) << sim.output();
  const std::string a = test::read_text((dir / "sim/recording.csv").string());
  const std::string b = test::read_text((r.folder / "recording.csv").string());
  ASSERT_GT(a.size(), 100000u) << "the simulator recorded too little";
  const auto at = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  EXPECT_TRUE(at.first == a.end() && at.second == b.end())
      << "the recordings differ from byte " << (at.first - a.begin()) << " (sim " << a.size()
      << " bytes, deploy " << b.size() << ")";
  if (!HasFailure()) fs::remove_all(dir);
}

// The names in a folder, sorted ("" when it does not exist).
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0;
}

// With dds.security, each host's remote folder holds only its own components' keys while the
// run is on (the namespaces share this machine's /tmp, so the test sees them), and nothing
// of them is left anywhere after it, the gathered run folder included.
TEST(Deploy, SecuredEachHostGetsOnlyItsOwnKeysAndNoneAreLeft) {
  SKIP_WITHOUT_NETNS();
  Testbed bed(2, false);
  ASSERT_TRUE(bed.ok());
  const fs::path dir = temp_dir("secured");
  const std::string ks = (dir / "keys").string();
  test::Tether init({"security", "init", source("deployment/two-hosts.yaml"), "--out", ks});
  ASSERT_EQ(init.wait_exit(60), 0) << init.output();
  std::vector<std::string> args = {"deploy",
                                   source("deployment/two-hosts.yaml"),
                                   "--quiet",
                                   "--out",
                                   (dir / "run").string(),
                                   "--set",
                                   "duration_s=3",
                                   "--set",
                                   "dds.security.dir=" + ks};
  for (const auto& s : runners(kTwo)) args.push_back(s);
  test::Tether t(args);
  const std::string remote = "/tmp/tether-run-" + std::to_string(t.pid()) + "-";
  // Bounded: the keys go out before any host's launch starts, and stay for the whole run.
  const std::int64_t until = test::monotonic_ns() + 60'000'000'000LL;
  while (!fs::exists(remote + "lab/part") && test::monotonic_ns() < until &&
         ::kill(t.pid(), 0) == 0) {
    t.wait_for("\x01", 0.01);  // reads its output meanwhile, 10 ms at a time
  }
  const auto ops = names_in(remote + "ops/keys/participants");
  const auto lab = names_in(remote + "lab/keys/participants");
  const auto top = names_in(remote + "ops/keys");
  const unsigned key_mode = mode_of(remote + "lab/keys/participants/slave/key.pem");
  const unsigned dir_mode = mode_of(remote + "lab/keys");
  const int rc = t.wait_exit(90);
  // A known defect, open under the security issue: now and then two secured participants
  // never match (more often under load), and a longer discovery timeout does not help; fresh
  // ones do, so deploy starts every host again (dds.security.discovery_attempts, 3). Only when
  // every attempt failed does the run stop before the keys can be looked at: shown as
  // skipped, with the line that says so.
  if (rc != 0 && t.output().find("FAILED discovery") != std::string::npos) {
    GTEST_SKIP() << "secured discovery did not complete in any attempt (known defect): "
                 << t.output();
  }
  if (t.output().find("discovery did not complete; starting every one of its hosts again") !=
      std::string::npos) {
    std::cout << "[   NOTE   ] secured discovery needed more than one attempt\n";
  }
  EXPECT_EQ(rc, 0) << t.output();
  EXPECT_EQ(ops, (std::vector<std::string>{"controller", "master", "operator"}));
  EXPECT_EQ(lab, (std::vector<std::string>{"environment", "relay", "slave"}));
  EXPECT_EQ(top, (std::vector<std::string>{"governance.p7s", "identity_ca.cert.pem", "participants",
                                           "permissions_ca.cert.pem"}))
      << "never ca/";
  EXPECT_EQ(key_mode, 0600u);
  EXPECT_EQ(dir_mode, 0700u);
  EXPECT_FALSE(fs::exists(remote + "ops"));
  EXPECT_FALSE(fs::exists(remote + "lab"));
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir / "run", ec)) {
    EXPECT_NE(e.path().filename().string(), "key.pem") << e.path();
  }
  const std::string summary = test::read_text((dir / "run/summary.json").string());
  // Secured, they matched: any sample proves it (how many depends on how long secured
  // discovery took on a loaded machine: 600 of 3000 in one CI run).
  EXPECT_GT(json_number(summary, "samples_in", "slave"), 0) << "secured, they matched";
  EXPECT_EQ(bed.leftovers(), "");
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(Deploy, ThreeHostsThroughADiscoveryServerWithMulticastBlocked) {
  SKIP_WITHOUT_NETNS();
  Testbed bed(3, true);
  ASSERT_TRUE(bed.ok());
  // The filter works: multicast discovery finds nobody, and the run stops, bounded.
  const Deployed m =
      deploy("three-hosts.yaml", kThree,
             {"duration_s=3", "discovery={mode: multicast}", "dds.discovery_timeout_s=3"},
             temp_dir("blocked"), 60);
  EXPECT_EQ(m.exit_code, 1) << m.output;
  EXPECT_NE(m.output.find("FAILED discovery"), std::string::npos) << m.output;
  EXPECT_FALSE(fs::exists(m.folder));
  EXPECT_EQ(bed.leftovers(), "");

  const Deployed r = deploy("three-hosts.yaml", kThree, {"duration_s=4"}, temp_dir("server"), 60);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(json_string(r.summary, "discovery"), "server");
  EXPECT_EQ(json_string(r.summary, "netns", "controller"), Testbed::netns_id(2));
  EXPECT_TRUE(fs::exists(r.folder / "hosts/control/logs/discovery-server.log"));
  EXPECT_EQ(bed.leftovers(), "");
  if (!HasFailure()) {
    fs::remove_all(r.folder.parent_path());
    fs::remove_all(m.folder.parent_path());
  }
  // Bounded and tracking if the machine kept 1 kHz.
  TETHER_SKIP_IF_OVERLOADED(r.summary);
  EXPECT_NE(r.summary.find("\"diverged\": false"), std::string::npos) << r.summary;
  EXPECT_LT(json_number(r.summary, "rms_xm_minus_xs_m"), 2e-3);
}

class DeployRefused : public ::testing::Test {
 protected:
  void SetUp() override {
    SKIP_WITHOUT_NETNS();
    bed_ = std::make_unique<Testbed>(2, false);
    ASSERT_TRUE(bed_->ok());
  }
  // Refused, bounded, nothing kept and nothing left running in any namespace.
  void expect_refused(const std::vector<std::string>& sets, const std::string& fragment,
                      double bound_s) {
    const Deployed r = deploy("two-hosts.yaml", kTwo, sets, temp_dir("refused"), bound_s);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n"
                                                          << r.output;
    EXPECT_FALSE(fs::exists(r.folder));
    EXPECT_EQ(bed_->leftovers(), "");
    // Nor is any host's part of the run folder left where its launch wrote it.
    EXPECT_EQ(capture("ls /tmp | grep '^tether-run-[0-9]*-\\(ops\\|lab\\)' || true"), "");
    fs::remove_all(r.folder.parent_path());
  }
  std::unique_ptr<Testbed> bed_;
};

TEST_F(DeployRefused, ARunnerThatFailsNamesTheHostAndTheRunner) {
  expect_refused({"duration_s=3", "hosts.lab.runner=ip netns exec " + kPrefix + "-nosuch"},
                 "host lab: its runner 'ip netns exec " + kPrefix + "-nosuch' ended (exit", 30);
}

TEST_F(DeployRefused, AnInterfaceThatDoesNotExistOnItsHostNamesFileLineAndHost) {
  expect_refused({"duration_s=3", "hosts.lab.interface=eth9"},
                 "hosts.lab.interface: 'eth9' does not exist on host 'lab' (its interfaces: eth0, "
                 "lo)",
                 30);
}

TEST_F(DeployRefused, AHostThatNeverComesUpIsNamedWithinTheBound) {
  const std::int64_t start = test::monotonic_ns();
  expect_refused(
      {"duration_s=3", "dds.discovery_timeout_s=2", "hosts.lab.runner=sh -c 'sleep 600' --"},
      "host lab never came up: no answer through its runner 'sh -c 'sleep 600' --' "
      "within 2 s",
      40);
  EXPECT_LT((test::monotonic_ns() - start) * 1e-9, 25.0);
}

TEST_F(DeployRefused, CtrlCStopsEveryHostAndKeepsWhatRan) {
  const fs::path dir = temp_dir("interrupted");
  std::vector<std::string> args = {"deploy",
                                   source("deployment/two-hosts.yaml"),
                                   "--quiet",
                                   "--out",
                                   (dir / "run").string(),
                                   "--set",
                                   "duration_s=60"};
  for (const auto& s : runners(kTwo)) args.push_back(s);
  test::Tether t(args);
  ASSERT_TRUE(t.wait_for("hosts running", 60)) << t.output();
  const std::int64_t sent = test::monotonic_ns();
  kill(t.pid(), SIGINT);
  EXPECT_EQ(t.wait_exit(30), 1) << t.output();
  EXPECT_LT((test::monotonic_ns() - sent) * 1e-9, 15.0);
  EXPECT_NE(t.output().find("error: " + source("deployment/two-hosts.yaml") + ": interrupted"),
            std::string::npos)
      << t.output();
  EXPECT_EQ(bed_->leftovers(), "");
  // What ran until then is gathered and summarised.
  const std::string summary = test::read_text((dir / "run/summary.json").string());
  EXPECT_NE(summary.find("\"failed\": true"), std::string::npos) << summary;
  EXPECT_GT(json_number(summary, "ticks", "controller"), 0);
  EXPECT_LT(json_number(summary, "ticks", "controller"), 60000);
  fs::remove_all(dir);
}

// A run that fails once it has started: every host is stopped, deploy exits naming the host,
// nothing is left running in any namespace nor of any host's part under /tmp, and what ran is
// gathered and summarised.
class DeployFails : public ::testing::Test {
 protected:
  void SetUp() override {
    SKIP_WITHOUT_NETNS();
    bed_ = std::make_unique<Testbed>(2, false);
    ASSERT_TRUE(bed_->ok());
    dir_ = temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // Starts the deployment and returns once both hosts have started their components on the
  // epoch and the run has been on for `run_s` (the hosts share this machine's monotonic clock,
  // on which each launch logs its epoch).
  std::unique_ptr<test::Tether> start(const std::vector<std::string>& sets, double run_s = 1.0) {
    std::vector<std::string> args = {"deploy", source("deployment/two-hosts.yaml"), "--quiet",
                                     "--out", (dir_ / "run").string()};
    for (const auto& s : runners(kTwo)) args.push_back(s);
    for (const auto& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    auto t = std::make_unique<test::Tether>(args);
    std::int64_t epoch = 0;
    for (const std::string host : {"ops", "lab"}) {
      // A host's lines come whole (deploy copies complete lines of its log).
      const std::string line = host + " | [run] info: two-hosts: 3 components running";
      EXPECT_TRUE(t->wait_for(line, 60)) << t->output();
      const auto at = t->output().find(" from epoch ", t->output().find(line));
      if (at == std::string::npos) continue;
      epoch = std::max<std::int64_t>(epoch, std::atoll(t->output().c_str() + at + 12));
    }
    const std::int64_t until = epoch + static_cast<std::int64_t>(run_s * 1e9);
    timespec ts{until / 1'000'000'000, until % 1'000'000'000};
    if (epoch > 0) clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    return t;
  }
  // The `tether launch` of a host, a child of deploy (`ip netns exec` execs it).
  static pid_t launch_of(const test::Tether& t, const std::string& host) {
    const auto pids = test::children_matching(t.pid(), " --host " + host + " ");
    return pids.size() == 1 ? pids[0] : -1;
  }
  // Nothing running in any namespace, no part of any host left under /tmp.
  void expect_nothing_left(pid_t deploy) {
    EXPECT_EQ(bed_->leftovers(), "");
    EXPECT_EQ(capture("ls -a /tmp | grep 'tether-run-" + std::to_string(deploy) + "-' || true"),
              "");
  }
  std::string summary() const { return test::read_text((dir_ / "run/summary.json").string()); }
  std::string error(const std::string& what) const {
    return "error: " + source("deployment/two-hosts.yaml") + ": " + what;
  }
  std::unique_ptr<Testbed> bed_;
  fs::path dir_;
};

TEST_F(DeployFails, AHostsLauncherKilledStopsEveryHostAndNamesTheHost) {
  const auto t = start({"duration_s=60"});
  const pid_t lab = launch_of(*t, "lab");
  ASSERT_GT(lab, 0) << t->output();
  ASSERT_EQ(kill(lab, SIGKILL), 0);
  const std::int64_t killed = test::monotonic_ns();
  EXPECT_EQ(t->wait_exit(60), 1) << t->output();
  EXPECT_LT((test::monotonic_ns() - killed) * 1e-9, 20.0) << "the other host ran on";
  EXPECT_NE(
      t->output().find(error("host lab: launch ended (signal 9 (Killed)) before it was done")),
      std::string::npos)
      << t->output();
  expect_nothing_left(t->pid());
  // The host that was stopped is gathered; the killed one's components stopped with it.
  const std::string s = summary();
  EXPECT_NE(s.find("\"failed\": true"), std::string::npos) << s;
  EXPECT_TRUE(fs::exists(dir_ / "run/hosts/ops/host.json"));
  EXPECT_FALSE(fs::exists(dir_ / "run/hosts/lab"));
  EXPECT_LT(json_number(s, "ticks", "controller"), 60000);
}

TEST_F(DeployFails, AComponentDyingOnARemoteHostStopsEveryHostAndNamesHostAndComponent) {
  const auto t = start({"duration_s=60"});
  const pid_t lab = launch_of(*t, "lab");
  ASSERT_GT(lab, 0) << t->output();
  const auto slave = test::children_matching(lab, "component slave");
  ASSERT_EQ(slave.size(), 1u) << t->output();
  ASSERT_EQ(kill(slave[0], SIGKILL), 0);
  const std::int64_t killed = test::monotonic_ns();
  EXPECT_EQ(t->wait_exit(60), 1) << t->output();
  EXPECT_LT((test::monotonic_ns() - killed) * 1e-9, 20.0) << "the run went on";
  EXPECT_NE(t->output().find(
                error("host lab: slave (pid " + std::to_string(slave[0]) + ") died at t = ")),
            std::string::npos)
      << t->output();
  EXPECT_NE(t->output().find("signal 9 (Killed)"), std::string::npos);
  expect_nothing_left(t->pid());
  // Both hosts finished their parts (the slave's table up to its death recovered on lab).
  const std::string s = summary();
  EXPECT_NE(s.find("\"failed\": true"), std::string::npos) << s;
  EXPECT_NE(json_string(s, "exit", "slave").find("signal 9"), std::string::npos) << s;
  EXPECT_TRUE(fs::exists(dir_ / "run/hosts/ops/host.json"));
  EXPECT_TRUE(fs::exists(dir_ / "run/hosts/lab/host.json"));
  EXPECT_GT(test::csv_column((dir_ / "run/slave.csv").string(), "t").size(), 500u);
  EXPECT_LT(json_number(s, "ticks", "controller"), 60000);
}

// Divergence is a result, as under `run` (exit 0, "diverged": true), but it stops every host
// at once, and the log names the host where it happened.
TEST_F(DeployFails, ADivergenceStopsEveryHostAndNamesTheHost) {
  const std::int64_t begun = test::monotonic_ns();
  const auto t = start(
      {"duration_s=40", "controller.delay_model=constant", "controller.constant_delay_s=0.1"});
  EXPECT_EQ(t->wait_exit(90), 0) << t->output();
  EXPECT_LT((test::monotonic_ns() - begun) * 1e-9, 30.0) << "the run did not stop itself";
  // Every component watches its signals' bounds, so the first host to see the divergence may
  // be either (the slave's position on lab, the controller's state on ops): the log names the
  // one that saw it first, and that host's part says so.
  const std::string& out = t->output();
  const auto at = out.find("[deploy] warning: two-hosts diverged at ");
  ASSERT_NE(at, std::string::npos) << out;
  const auto host_at = out.find(" on host ", at);
  ASSERT_NE(host_at, std::string::npos) << out;
  const std::string host = out.substr(host_at + 9, out.find(':', host_at) - host_at - 9);
  ASSERT_TRUE(host == "ops" || host == "lab") << host;
  expect_nothing_left(t->pid());
  const std::string s = summary();
  EXPECT_NE(s.find("\"diverged\": true"), std::string::npos) << s;
  EXPECT_LT(json_number(s, "diverged_at_s"), 10.0);
  // The naming host saw it; each host's part was written and gathered.
  const std::string seen = test::read_text((dir_ / "run/hosts" / host / "host.json").string());
  EXPECT_NE(seen.find("\"diverged\": true"), std::string::npos) << seen;
  EXPECT_TRUE(fs::exists(dir_ / "run/hosts/ops/host.json"));
  EXPECT_TRUE(fs::exists(dir_ / "run/hosts/lab/host.json"));
  EXPECT_LT(json_number(s, "ticks", "slave"), 20000);
}

TEST_F(DeployFails, ACopyBackThatFailsNamesTheHostAndLeavesNothingThere) {
  // lab's runner runs everything but tar: the run completes, its part cannot come back.
  const std::string runner =
      "sh -c '[ \"$1\" = tar ] && exit 3; exec ip netns exec " + Testbed::ns(2) + " \"$@\"' --";
  const auto t = start({"duration_s=3", "hosts.lab.runner=" + runner});
  EXPECT_EQ(t->wait_exit(60), 1) << t->output();
  EXPECT_NE(
      t->output().find(error("host lab: could not copy /tmp/tether-run-" +
                             std::to_string(t->pid()) + "-lab/part back through '" + runner + "'")),
      std::string::npos)
      << t->output();
  expect_nothing_left(t->pid());
  const std::string s = summary();
  EXPECT_NE(s.find("\"failed\": true"), std::string::npos) << s;
  EXPECT_TRUE(fs::exists(dir_ / "run/hosts/ops/host.json"));
  EXPECT_FALSE(fs::exists(dir_ / "run/hosts/lab"));
  EXPECT_FALSE(fs::exists(dir_ / "run/hosts/lab.tar"));
}

}  // namespace
}  // namespace tether
