// The CI soak's verdict is real: re-evaluated from its folder (`tether soak --check`) it
// passes as the run did, and with a constraint tightened below what the run achieved it
// fails with a non-zero exit naming that constraint. Needs the folder of the soak.ci test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

const std::string kSpec = std::string(TETHER_SOURCE_DIR) + "/tests/soak/ci.yaml";

// The measured value of a constraint in a soak-report.json (NaN when there is none).
double measured(const std::string& report, const std::string& name) {
  const auto j = nlohmann::json::parse(report, nullptr, false);
  if (j.is_discarded() || !j.contains("constraints")) return std::nan("");
  for (const auto& c : j["constraints"]) {
    if (c["name"] == name && c["measured"].is_number()) return c["measured"].get<double>();
  }
  return std::nan("");
}

// The report's faults of one kind.
std::vector<nlohmann::json> faults_of(const std::string& report, const std::string& kind) {
  std::vector<nlohmann::json> out;
  const nlohmann::json j = nlohmann::json::parse(report);  // kept: the loop refers into it
  for (const auto& f : j["faults"]) {
    if (f["kind"] == kind) out.push_back(f);
  }
  return out;
}

// Rewrites, in the CSV at `path`, every value of the columns `pick` selects with `value`.
template <class Pick, class Value>
void rewrite_columns(const fs::path& path, Pick pick, Value value) {
  std::ifstream in(path);
  std::string header, line, text;
  std::getline(in, header);
  std::vector<bool> picked;
  std::stringstream h(header);
  for (std::string col; std::getline(h, col, ',');) picked.push_back(pick(col));
  text = header + "\n";
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t i = 0;
    for (std::string v; std::getline(row, v, ','); ++i) {
      text += (i ? "," : "") + (i < picked.size() && picked[i] ? value(v) : v);
    }
    text += "\n";
  }
  in.close();
  std::ofstream(path, std::ios::trunc) << text;
}

class SoakCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::path(::testing::TempDir()) /
           ("tether-soakcheck-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(out_);
    report_ = test::read_text(std::string(TETHER_SOAK_CI_DIR) + "/soak-report.json");
    ASSERT_FALSE(report_.empty()) << "run the soak.ci test first (ctest fixture)";
  }
  void TearDown() override { fs::remove_all(out_); }

  int check(const std::vector<std::string>& sets, std::string& output,
            const std::string& dir = TETHER_SOAK_CI_DIR) {
    std::vector<std::string> args = {"soak", kSpec, "--check", dir, "--out", out_.string()};
    for (const auto& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    test::Tether t(args);
    const int rc = t.wait_exit(120);
    output = t.output();
    return rc;
  }
  fs::path out_;
  std::string report_;
};

TEST_F(SoakCheck, TheRunPassedAndReEvaluatesToTheSameVerdict) {
  EXPECT_TRUE(nlohmann::json::parse(report_)["pass"].get<bool>()) << report_;
  std::string out;
  EXPECT_EQ(check({}, out), 0) << out;
  EXPECT_NE(out.find("soak: PASS"), std::string::npos) << out;
  const std::string again = test::read_text((out_ / "soak-report.json").string());
  for (const char* c : {"tracking.rms_xm_minus_xs_m", "input_age_p99_ms", "cpu_cores"}) {
    EXPECT_EQ(measured(again, c), measured(report_, c)) << c;
  }
  // Every fault kind is in it, and each recovered within its stated bound.
  for (const char* k : {"loss", "burst_loss", "duplicate", "reorder", "spike", "fast_fall",
                        "blackout", "mute", "kill"}) {
    const auto fs = faults_of(report_, k);
    EXPECT_FALSE(fs.empty()) << k;
    for (const auto& f : fs) EXPECT_TRUE(f["pass"].get<bool>()) << f.dump();
  }
  EXPECT_TRUE(nlohmann::json::parse(report_)["pass"].get<bool>()) << report_;
}

TEST_F(SoakCheck, TrackingBoundBelowTheRunFailsNamingIt) {
  const double rms = measured(report_, "tracking.rms_xm_minus_xs_m");
  ASSERT_GT(rms, 0.0);
  std::ostringstream set;
  set << "constraints.tracking.rms_xm_minus_xs_m=" << rms * 0.5;
  std::string out;
  EXPECT_EQ(check({set.str()}, out), 1) << out;
  EXPECT_NE(out.find("error: soak failed: tracking.rms_xm_minus_xs_m\n"), std::string::npos) << out;
  const std::string r = test::read_text((out_ / "soak-report.json").string());
  EXPECT_EQ(nlohmann::json::parse(r)["failed"], nlohmann::json({"tracking.rms_xm_minus_xs_m"}))
      << r;
}

// The input age is in whole periods, and a run whose delayed inputs are fresh at more than 99 %
// of its ticks measures a p99 of 0, below which no bound exists. So the age is checked on a
// copy of the folder whose master received each command 3 ms late: the worst input per tick
// is then at least 3 ms old, at every tick.
TEST_F(SoakCheck, InputAgeAndCpuBoundsBelowTheRunFailNamingBoth) {
  const double cpu = measured(report_, "cpu_cores");
  ASSERT_GT(cpu, 0.0);
  const fs::path copy = out_.string() + "-folder";
  fs::remove_all(copy);
  fs::copy(TETHER_SOAK_CI_DIR, copy, fs::copy_options::recursive);
  rewrite_columns(
      copy / "run/master.csv", [](const std::string& c) { return c == "age_command_ms"; },
      [](const std::string& v) { return std::to_string(std::max(3.0, std::atof(v.c_str()))); });
  std::string out;
  EXPECT_EQ(check({}, out, copy.string()), 0) << out;
  const double age =
      measured(test::read_text((out_ / "soak-report.json").string()), "input_age_p99_ms");
  ASSERT_GE(age, 3.0);
  std::ostringstream a, c;
  a << "constraints.input_age_p99_ms=" << age * 0.5;
  c << "constraints.cpu_cores=" << cpu * 0.5;
  EXPECT_EQ(check({a.str(), c.str()}, out, copy.string()), 1) << out;
  EXPECT_NE(out.find("error: soak failed: input_age_p99_ms, cpu_cores"), std::string::npos) << out;
  EXPECT_NE(out.find("FAIL  input_age_p99_ms"), std::string::npos) << out;
  fs::remove_all(copy);
}

// The evidence of a relay fault is the relay's own counters: each of the run's relay faults
// touched samples, and the same folder with the relay's counters zeroed (a relay that did
// nothing) fails, naming why.
TEST_F(SoakCheck, ARelayFaultPassesOnlyWithTheRelaysCountersAsEvidence) {
  for (const char* k :
       {"loss", "burst_loss", "duplicate", "reorder", "spike", "fast_fall", "blackout"}) {
    const auto fs = faults_of(report_, k);
    ASSERT_FALSE(fs.empty()) << k;
    for (const auto& f : fs) {
      ASSERT_TRUE(f["evidence"].is_number()) << f.dump();
      EXPECT_GT(f["evidence"].get<double>(), 0.0) << k << " touched nothing";
    }
  }
  const fs::path copy = out_.string() + "-folder";
  fs::remove_all(copy);
  fs::copy(TETHER_SOAK_CI_DIR, copy, fs::copy_options::recursive);
  const fs::path relay = copy / "run/relay.csv";
  int zeroed = 0;
  rewrite_columns(
      relay,
      [&zeroed](const std::string& c) {
        const bool fault = c.rfind("fault.", 0) == 0;
        zeroed += fault ? 1 : 0;
        return fault;
      },
      [](const std::string&) { return std::string("0"); });
  ASSERT_EQ(zeroed, 7);
  std::string out;
  EXPECT_EQ(check({}, out, copy.string()), 1) << out;
  const std::string r = test::read_text((out_ / "soak-report.json").string());
  std::size_t notes = 0;
  const nlohmann::json report = nlohmann::json::parse(r);
  for (const auto& f : report["faults"]) {
    if (f["note"] == "not applied: the relay's counters show no sample touched") ++notes;
  }
  EXPECT_EQ(notes, 7u) << r;
  fs::remove_all(copy);
}

}  // namespace
}  // namespace tether
