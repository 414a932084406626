// `tether run` with `dds.security`: every participant of the run secured with its keys from
// the deployment's keystore, and a keystore that cannot run it refused before anything starts.
// Domains 160-164.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "security/support.h"
#include "support/summary.h"

namespace tether::test {
namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml";
constexpr double kBound_s = 120.0;  // every wait
// The secured run: 2 s of the paper's scenario at 1 kHz. Security costs about 200 µs of CPU
// per delivered sample on this machine (docs/results/security.md), so a secured 1 kHz run is
// overloaded on two cores; the test asserts what does not depend on the rate: it starts, its
// samples flow between the six secured participants, and an outsider gets nothing.
const std::vector<std::string> kShort = {"--set", "duration_s=2"};

std::string domain_set(int domain) {
  return "dds.domain=" + std::to_string(domain);
}

// A keystore for the paper deployment on `domain`, made by `tether security init`.
std::string make_keystore(const TempDir& tmp, int domain) {
  const std::string ks = tmp / ("ks" + std::to_string(domain));
  Tether init({"security", "init", kPaper, "--out", ks, "--set", domain_set(domain)});
  EXPECT_EQ(init.wait_exit(kBound_s), 0) << init.output();
  return ks;
}

// Any file named key.pem under `dir`.
bool has_a_key(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (e.path().filename() == "key.pem") return true;
  }
  return false;
}

struct Ran {
  int rc = -1;
  std::string output;
};

Ran tether_run(int domain, const std::string& keystore, const std::string& out,
               const std::vector<std::string>& sets = kShort) {
  std::vector<std::string> a = {"run", kPaper, "--out", out, "--set", domain_set(domain)};
  a.insert(a.end(), sets.begin(), sets.end());
  if (!keystore.empty()) a.insert(a.end(), {"--set", "dds.security.dir=" + keystore});
  Tether t(a);
  Ran r;
  r.rc = t.wait_exit(kBound_s);
  r.output = t.output();
  return r;
}

// An unsecured reader of the controller's Commands on `domain`, there before the run.
std::vector<std::string> outsider(int domain) {
  return {TETHER_SECURITY_PEER,
          "--role",
          "reader",
          "--qos",
          std::string(TETHER_SOURCE_DIR) + "/qos/tether.xml",
          "--domain",
          std::to_string(domain),
          "--topic",
          "tether/command",
          "--until",
          "1000000000",
          "--seconds",
          std::to_string(kBound_s)};
}

std::map<std::string, long> outsider_result(Child& c) {
  c.close_stdin();
  EXPECT_EQ(c.wait_exit(kBound_s), 0) << c.output();
  return result_of(c.output());
}

TEST(SecuredRun, RunsWithEveryParticipantSecuredAndAnOutsiderGetsNothing) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const int domain = 160;
  const std::string ks = make_keystore(tmp, domain);
  Child spy(outsider(domain));
  ASSERT_TRUE(spy.wait_for("READY", kBound_s)) << spy.output();
  const Ran run = tether_run(domain, ks, tmp / "run");
  const auto seen = outsider_result(spy);
  ASSERT_EQ(run.rc, 0) << run.output;
  // Secured, the components discovered and matched each other: the controller's commands
  // reached the devices.
  const std::string slave = read_text(tmp / "run/slave.json");
  // Any sample proves they matched; how many depends on how long secured discovery took in
  // a 2 s run (884 of 4000 under a parallel ctest in CI).
  EXPECT_GT(json_number(slave, "samples_in"), 0) << slave;
  EXPECT_EQ(seen.at("participant"), 1);
  EXPECT_EQ(seen.at("endpoints"), 0) << "the outsider learnt of no secured writer or reader";
  EXPECT_EQ(seen.at("received"), 0);
  EXPECT_TRUE(fs::exists(tmp / "run/summary.json"));
  EXPECT_FALSE(has_a_key(tmp / "run")) << "keys are never copied into a run folder";
}

// The same outsider beside the same run without security: it discovers the run's endpoints
// and reads its Commands, so the test above passes because of security.
TEST(SecuredRun, ControlAnOutsiderReadsAnUnsecuredRun) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const int domain = 161;
  Child spy(outsider(domain));
  ASSERT_TRUE(spy.wait_for("READY", kBound_s)) << spy.output();
  const Ran run = tether_run(domain, "", tmp / "run");
  const auto seen = outsider_result(spy);
  ASSERT_EQ(run.rc, 0) << run.output;
  // Any sample proves it: how many depends on when its discovery completed in a 2 s run
  // (380 of 2000 under a parallel ctest here), which is not what is tested.
  EXPECT_GT(seen.at("endpoints"), 0);
  EXPECT_GT(seen.at("received"), 0);
}

// Secured, the paper's run tracks as the same deployment does in the lockstep simulator, as
// far as the machine keeps 1 kHz with the cost of security (skipped, with the figure, when
// it does not): security changes who may talk, not what the controller does.
TEST(SecuredRun, PaperTracksAsTheSimulatorDoes) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const int domain = 164;
  const std::string ks = make_keystore(tmp, domain);
  const Ran run = tether_run(domain, ks, tmp / "run", {"--set", "duration_s=20"});
  ASSERT_EQ(run.rc, 0) << run.output;
  const std::string summary = read_text(tmp / "run/summary.json");
  TETHER_SKIP_IF_OVERLOADED(summary);
  Tether sim({"sim", kPaper, "--quiet", "--out", tmp / "sim", "--set", "duration_s=20"});
  ASSERT_EQ(sim.wait_exit(kBound_s), 0) << sim.output();
  const std::string s = read_text(tmp / "sim/summary.json");
  EXPECT_NE(summary.find("\"diverged\": false"), std::string::npos) << summary;
  // The bound of the unsecured deploy test: timing alone separates the two runtimes.
  const double rms = json_number(summary, "rms_xm_minus_xs_m");
  const double rms_sim = json_number(s, "rms_xm_minus_xs_m");
  EXPECT_LT(rms, 1.5 * rms_sim + 2e-4) << "secured run " << rms << " m, sim " << rms_sim << " m";
}

// Refused with exit 2 before any process or file exists, naming the deployment's key, the
// keystore's file and the participant.
void expect_refused(const Ran& r, const std::string& out, const std::vector<std::string>& named) {
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("dds.security.dir"), std::string::npos) << r.output;
  for (const auto& n : named)
    EXPECT_NE(r.output.find(n), std::string::npos) << n << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing half-started";
}

TEST(SecuredRun, RefusesAMissingKeystore) {
  TempDir tmp;
  const std::string none = tmp / "no-such-keystore";
  expect_refused(tether_run(162, none, tmp / "run"), tmp / "run", {none});
}

TEST(SecuredRun, RefusesAKeyOthersCanReadNamingItsParticipant) {
  TempDir tmp;
  const std::string ks = make_keystore(tmp, 162);
  const std::string key = ks + "/participants/controller/key.pem";
  ASSERT_EQ(::chmod(key.c_str(), 0644), 0);
  expect_refused(tether_run(162, ks, tmp / "run"), tmp / "run", {key, "'controller'"});
}

TEST(SecuredRun, RefusesAKeystoreMadeForAnotherDomain) {
  TempDir tmp;
  const std::string ks = make_keystore(tmp, 162);
  expect_refused(tether_run(163, ks, tmp / "run"), tmp / "run",
                 {ks + "/governance.p7s", "domain 163"});
}

TEST(SecuredRun, MonitorAndSoakRefuseABadKeystoreToo) {
  TempDir tmp;
  const std::string none = tmp / "no-such-keystore";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"monitor", "--deployment", kPaper, "--set",
                                 "dds.security.dir=" + none},
        std::vector<std::string>{"soak", std::string(TETHER_SOURCE_DIR) + "/tests/soak/ci.yaml",
                                 "--out", tmp / "soak", "--set",
                                 "set=[\"dds.security.dir=" + none + "\"]"}}) {
    Tether t(args);
    const int rc = t.wait_exit(kBound_s);
    EXPECT_EQ(rc, 2) << args[0] << ": " << t.output();
    EXPECT_NE(t.output().find("dds.security.dir"), std::string::npos) << t.output();
    EXPECT_NE(t.output().find(none), std::string::npos) << t.output();
  }
  EXPECT_FALSE(fs::exists(tmp / "soak"));
}

}  // namespace
}  // namespace tether::test
