// `tether sim` as a user runs it: bad input gets one clear error naming file:line and the
// key, a non-zero exit, and no run folder; a good run writes a complete one.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tether {
namespace {
namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result run(const std::string& args) {
  const std::string cmd = std::string(TETHER_BIN) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class SimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("tether-cli-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    paper_ = read(std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml");
    ASSERT_FALSE(paper_.empty());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // paper.yaml with one line replaced; returns the file's path.
  std::string variant(const std::string& from, const std::string& to) {
    return variants({{from, to}});
  }
  // paper.yaml with each (from, to) replaced in turn.
  std::string variants(const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string text = paper_;
    for (const auto& [from, to] : edits) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    const std::string path = (dir_ / "bad.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  // 1-based line of the first occurrence of `needle` in the variant text.
  int line_of(const std::string& path, const std::string& needle) {
    const std::string text = read(path);
    const auto at = text.find(needle);
    return 1 +
           static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  }
  void expect_rejected(const std::string& file, const std::string& expected_fragment) {
    expect_rejected(file, std::vector<std::string>{expected_fragment});
  }
  void expect_rejected(const std::string& file, const std::vector<std::string>& fragments) {
    const std::string out = (dir_ / "run").string();
    const Result r = run("sim " + file + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& expected_fragment : fragments) {
      EXPECT_NE(r.output.find(expected_fragment), std::string::npos)
          << "expected '" << expected_fragment << "' in:\n"
          << r.output;
    }
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one error line:\n"
                                                                     << r.output;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(dir_)) {
      EXPECT_EQ(e.path().filename().string().find(".run.partial"), std::string::npos);
    }
  }

  fs::path dir_;
  std::string paper_;
};

TEST_F(SimCli, UnknownKeyIsNamedWithItsLine) {
  const std::string f = variant("  lambda: 10\n", "  lambda: 10\n  lamda: 12\n");
  expect_rejected(
      f, f + ":" + std::to_string(line_of(f, "lamda")) + ": controller.lamda: unknown key");
}

TEST_F(SimCli, AMisspeltKeySaysWhichKeyItMeant) {
  const std::string f = variant("  lambda: 10\n", "  lambda: 10\n  lamda: 12\n");
  expect_rejected(f, f + ":" + std::to_string(line_of(f, "lamda")) +
                         ": controller.lamda: unknown key (did you mean lambda?)");
}

TEST_F(SimCli, AMisspeltRequiredKeyIsNamedAtItsOwnLineNotAsMissing) {
  const std::string f = variant("duration_s: 40\n", "durration_s: 40\n");
  expect_rejected(f, f + ":" + std::to_string(line_of(f, "durration_s")) +
                         ": durration_s: unknown key (did you mean duration_s?)");
}

TEST_F(SimCli, AMissingKeyWithAValidSiblingIsStillMissing) {
  // theta_max is one letter pair from theta_min and read after it: not a misspelling.
  const std::string f =
      variant("  theta_min:  [0,     0.5,   0.3,   -20,    0,      0.5,   0.5]\n", "");
  expect_rejected(f, ": controller.theta_min: is required");
}

TEST_F(SimCli, ADuplicateKeyNamesBothLines) {
  const std::string f = variant("  lambda: 10\n", "  lambda: 10\n  lambda: 12\n");
  const int first = line_of(f, "lambda: 10"), second = line_of(f, "lambda: 12");
  expect_rejected(f, f + ":" + std::to_string(second) +
                         ": controller.lambda: duplicate key (also at line " +
                         std::to_string(first) + ")");
  // In a flow mapping too.
  const std::string g = variant("master: {mass: 1,", "master: {mass: 1, mass: 2,");
  expect_rejected(g, ": master.mass: duplicate key (also at line ");
}

TEST_F(SimCli, ADirectoryGivenAsTheDeploymentIsSaidSo) {
  expect_rejected(dir_.string(), dir_.string() + ": is a directory, not a deployment file");
  // A run folder: it says where its deployment is.
  const std::string run_dir = (dir_ / "good").string();
  const Result r = run("sim " + std::string(TETHER_SOURCE_DIR) +
                       "/deployment/paper.yaml --quiet --set duration_s=1 --out " + run_dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_rejected(run_dir,
                  "(a run folder? its deployment is " + run_dir + "/deployment.resolved.yaml)");
}

TEST_F(SimCli, ANameThatIsAPathIsRefused) {
  const std::string f = variant("name: paper\n", "name: ../../evil\n");
  expect_rejected(f, f + ":" + std::to_string(line_of(f, "name:")) +
                         ": name: must be a file name: no path separator or control character");
}

TEST_F(SimCli, AnEnormousDurationIsRefusedWithWhatItWouldWrite) {
  // Past what the run can be sized for at all: refused while the file is read.
  const std::string f = variant("duration_s: 40\n", "duration_s: 1e9\n");
  expect_rejected(f, {f + ":" + std::to_string(line_of(f, "duration_s")) +
                          ": duration_s: too long: 1e+09 s at period_s 0.001 s is 1e+12 ticks",
                      "a recording.csv of as many rows"});
  // Within that, but ten hours recorded at 1 kHz (14 GB): refused, with its size and what to
  // do. (With --record every=10 the same run starts:
  // RunFolderCli.CtrlCOfALongSimLeavesNoFolderBehind.)
  const std::string g = variant("duration_s: 40\n", "duration_s: 36000\n");
  expect_rejected(g, {g + ": duration_s: recording.csv would be about 1", " GB (36000001 rows of ",
                      "refused above 10 GB: --record every=N keeps one row in N ticks"});
}

TEST_F(SimCli, WrongTypeIsNamedWithItsLine) {
  const std::string f = variant("  lambda: 10\n", "  lambda: ten\n");
  expect_rejected(f, f + ":" + std::to_string(line_of(f, "lambda: ten")) +
                         ": controller.lambda: must be a number (got 'ten')");
}

TEST_F(SimCli, NegativeMassIsRejected) {
  const std::string f = variant("master: {mass: 1,", "master: {mass: -1,");
  expect_rejected(
      f, f + ":" + std::to_string(line_of(f, "master:")) + ": master.mass: must be > 0 (got -1)");
}

TEST_F(SimCli, MissingTraceFileIsNamed) {
  const std::string f =
      variant("  round_trip: {cosine: {mean: 0.1, amplitude: 0.1, period: 20, phase: 0}}",
              "  round_trip: {trace: {file: no-such-trace.csv}}");
  expect_rejected(f, ": relay.round_trip.trace.file: ");
  expect_rejected(f, "no-such-trace.csv: cannot open");
}

TEST_F(SimCli, KnotsOutOfOrderAreRejected) {
  const std::string f = variant("    - [4, -0.06]\n", "    - [0.5, -0.06]\n");
  expect_rejected(f, f + ":" + std::to_string(line_of(f, "[0.5, -0.06]")) +
                         ": operator.intent[2]: knot times must increase strictly");
}

TEST_F(SimCli, KnownProfileWithDelayRisingFasterThanTimeIsRejected) {
  const std::string f =
      variant("  round_trip: {cosine: {mean: 0.1, amplitude: 0.1, period: 20, phase: 0}}",
              "  round_trip: {expression: '0.5 + 0.4*sin(5*t)'}");
  expect_rejected(f, f + ":" + std::to_string(line_of(f, "round_trip:")) +
                         ": relay.round_trip: known profile has dd/dt = ");
}

TEST_F(SimCli, AnAxisCountOutOfRangeIsRejected) {
  const std::string f = variant("duration_s: 40\n", "duration_s: 40\naxes: 7\n");
  expect_rejected(f, f + ":" + std::to_string(line_of(f, "axes:")) +
                         ": axes: must be a whole number in [1, 6] (got 7)");
}

TEST_F(SimCli, APerAxisListOfTheWrongLengthNamesItsKeyAndTheAxes) {
  // Two axes (the second with its knots) and three masses for the master.
  const std::string f = variants({{"duration_s: 40\n", "duration_s: 40\naxes: 2\n"},
                                  {"  intent: ", "  intent_1: [[0, -0.3]]\n  intent: "},
                                  {"master: {mass: 1,", "master: {mass: [1, 2, 3],"}});
  expect_rejected(f, f + ":" + std::to_string(line_of(f, "master:")) +
                         ": master.mass: has 3 values: give one (every axis) or one per axis "
                         "(axes: 2)");
}

TEST_F(SimCli, AnAxisWithoutItsKnotsIsRejected) {
  const std::string f = variant("duration_s: 40\n", "duration_s: 40\naxes: 3\n");
  expect_rejected(f, ": operator.intent_1: is required: axis 1 needs its knots (axes: 3)");
}

TEST_F(SimCli, MissingDurationIsRejected) {
  const std::string f = variant("duration_s: 40\n", "");
  expect_rejected(f, ": duration_s: is required");
}

TEST_F(SimCli, BadOverrideIsNamedAsTheSetOption) {
  const std::string f = variant("name: paper\n", "name: paper\n");
  const std::string out = (dir_ / "run").string();
  const Result r = run("sim " + f + " --out " + out + " --set master.mass=-2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--set master.mass: master.mass: must be > 0 (got -2)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SimCli, YamlSyntaxErrorNamesTheLine) {
  const std::string f = variant("  lambda: 10\n", "  lambda: [10\n");
  const Result r = run("sim " + f + " --out " + (dir_ / "run").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(f + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("YAML syntax error"), std::string::npos) << r.output;
}

TEST_F(SimCli, GoodRunWritesACompleteRunFolder) {
  const std::string out = (dir_ / "run").string();
  const Result r = run("sim " + std::string(TETHER_SOURCE_DIR) +
                       "/deployment/paper.yaml --quiet --set duration_s=3 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, out + "\n");  // --quiet: the path alone
  const std::string summary = read(out + "/summary.json");
  for (const char* key :
       {"\"deployment\": \"paper\"", "\"mode\": \"sim\"", "\"duration_s\": 3", "\"wall_time_s\"",
        "\"diverged\": false", "\"diverged_at_s\": null", "\"rms_xm_minus_xs_m\"",
        "\"max_xm_minus_xs_m\"", "\"rms_xm_minus_xt_m\"", "\"max_xm_minus_xt_m\"",
        "\"rms_fh_minus_fe_contact_n\"", "\"max_fh_minus_fe_contact_n\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << " missing in\n" << summary;
  }
  std::ifstream rec(out + "/recording.csv");
  std::string header;
  std::getline(rec, header);
  for (const char* col : {"t", "x_m", "v_m", "x_s", "v_s", "x_t", "f_h", "f_e", "f_cm", "f_cs", "d",
                          "m", "q", "dq_dt", "theta1", "theta7", "y1", "y2"}) {
    EXPECT_NE(("," + header + ",").find(std::string(",") + col + ","), std::string::npos) << col;
  }
  long rows = 0;
  for (std::string line; std::getline(rec, line);) ++rows;
  EXPECT_EQ(rows, 3001);
  const std::string resolved = read(out + "/deployment.resolved.yaml");
  EXPECT_NE(resolved.find("duration_s: 3"), std::string::npos) << resolved;
}

TEST_F(SimCli, DivergedRunStillWritesItsFolderAndSaysWhen) {
  const std::string out = (dir_ / "run").string();
  const Result r = run("sim " + std::string(TETHER_SOURCE_DIR) +
                       "/deployment/paper-constant-delay-200ms.yaml --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = read(out + "/summary.json");
  EXPECT_NE(summary.find("\"diverged\": true"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("\"diverged_at_s\": null"), std::string::npos) << summary;
}

TEST_F(SimCli, EverySubcommandHasHelp) {
  const Result top = run("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.output.find("sim"), std::string::npos);
  const Result sim = run("sim --help");
  EXPECT_EQ(sim.exit_code, 0);
  EXPECT_NE(sim.output.find("--set"), std::string::npos);
  EXPECT_NE(sim.output.find("--out"), std::string::npos);
}

}  // namespace
}  // namespace tether
