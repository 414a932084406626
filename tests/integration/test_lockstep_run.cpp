// `tether run --lockstep`: every component its own process and DDS participant, each tick
// stepped once the inputs it needs for that tick have come, in the simulator's order. The
// recording is then `tether sim`'s, byte for byte: the paper scenario across its six
// processes (the relay's channels included), and the example graph of examples/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "support/process.h"
#include "support/summary.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

constexpr int kDomainPaper = 52;
constexpr int kDomainExample = 53;
constexpr int kDomainThreeAxes = 55;

fs::path scratch(const std::string& name) {
  return test::scratch_dir("lockstep", name);
}

// The first line where two files differ, or "" when they are the same bytes.
std::string first_difference(const fs::path& a, const fs::path& b) {
  std::istringstream x(test::read_text(a.string())), y(test::read_text(b.string()));
  std::string lx, ly;
  for (long n = 1;; ++n) {
    const bool gx = static_cast<bool>(std::getline(x, lx));
    const bool gy = static_cast<bool>(std::getline(y, ly));
    if (!gx && !gy) return "";
    if (gx != gy || lx != ly) {
      return "line " + std::to_string(n) + ":\n  sim:      " + (gx ? lx : "(end)") +
             "\n  lockstep: " + (gy ? ly : "(end)");
    }
  }
}

// Runs `file` in the simulator and with --lockstep, and compares the recordings.
void expect_same_recording(const std::string& file, const std::vector<std::string>& sets,
                           int domain, const std::string& name) {
  const fs::path dir = scratch(name);
  std::vector<std::string> sim = {"sim", file, "--quiet", "--out", (dir / "sim").string()};
  std::vector<std::string> run = {"run",        file,
                                  "--lockstep", "--quiet",
                                  "--out",      (dir / "lockstep").string(),
                                  "--set",      "dds.domain=" + std::to_string(domain)};
  for (const std::string& s : sets) {
    sim.insert(sim.end(), {"--set", s});
    run.insert(run.end(), {"--set", s});
  }
  test::Tether s(sim);
  ASSERT_EQ(s.wait_exit(120), 0) << s.output();
  // No clock: the run takes what its steps take. 300 s bounds a 5 s run on a loaded machine
  // (it takes about ten here); a lost peer fails it after 10 s on its own.
  test::Tether r(run);
  ASSERT_EQ(r.wait_exit(300), 0) << r.output();
  const std::string summary = test::read_text((dir / "lockstep/summary.json").string());
  EXPECT_NE(summary.find("\"failed\": false"), std::string::npos) << summary;
  EXPECT_EQ(first_difference(dir / "sim/recording.csv", dir / "lockstep/recording.csv"), "")
      << "the lockstep run's recording is not the simulator's";
  fs::remove_all(dir);
}

TEST(LockstepRun, ThePaperAcrossSixProcessesRecordsWhatTheSimulatorRecordsToTheByte) {
  // 5 s: free motion, the first contact and the delay's rise (its profile is the paper's).
  expect_same_recording(std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml", {"duration_s=5"},
                        kDomainPaper, "paper");
}

TEST(LockstepRun, AGraphOfItsOwnRecordsWhatTheSimulatorRecordsToo) {
  const fs::path dir = scratch("example-log");
  expect_same_recording(std::string(TETHER_SOURCE_DIR) + "/examples/pd-baseline.yaml",
                        {"duration_s=3", "components.log.path=" + (dir / "x_s.csv").string()},
                        kDomainExample, "example");
  fs::remove_all(dir);
}

TEST(LockstepRun, ThreeAxesAcrossSixProcessesRecordWhatTheSimulatorRecords) {
  // Every sample carries all three axes on the wire; the box's x and y faces just inside where
  // the slave starts, so its walls push from the first tick and their law travels too.
  expect_same_recording(std::string(TETHER_SOURCE_DIR) + "/deployment/three-axis-box.yaml",
                        {"duration_s=3", "environment.box.max=[-0.051, -0.0505, 0]"},
                        kDomainThreeAxes, "three-axes");
}

}  // namespace
}  // namespace tether
