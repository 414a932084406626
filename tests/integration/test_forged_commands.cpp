// An intruder without credentials publishes forged Commands on the slave's command topic
// during `tether run` (security off): sequence numbers from 2^40, f_cs = 5 N, at 1 kHz for
// 3 s. Without the devices' checks one such packet made every genuine command "older": the
// slave applied the forged force, went safe again and again, and the run diverged. Now the
// slave drops them at its input and counts them, and the run goes on as without them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "security/support.h"
#include "support/paper.h"
#include "support/process.h"
#include "support/summary.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

constexpr int kDomainForged = 155;  // the security peer's range (tests/security)

TEST(ForgedCommands, AnIntrudersCommandsAreRefusedAndTheRunIsUnaffected) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("tether-forged-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  test::Tether run({"run", test::source_path("deployment/paper.yaml"), "--quiet", "--out",
                    (dir / "run").string(), "--set", "duration_s=8", "--set",
                    "dds.domain=" + std::to_string(kDomainForged)});
  ASSERT_TRUE(run.wait_for("from epoch ", 60)) << run.output();
  // The intruder joins while the loop runs, with QoS that matches the slave's reader.
  const std::vector<std::string> args = {TETHER_SECURITY_PEER,
                                         "--role",
                                         "writer",
                                         "--qos",
                                         test::source_path("qos/tether.xml"),
                                         "--profile",
                                         "loopback_udp",
                                         "--domain",
                                         std::to_string(kDomainForged),
                                         "--topic",
                                         "tether/command_to_slave",
                                         "--value",
                                         "5",
                                         "--seq-start",
                                         "1099511627776",
                                         "--seconds",
                                         "3"};
  test::Child intruder(args);
  ASSERT_EQ(intruder.wait_exit(30), 0) << intruder.output();
  ASSERT_EQ(run.wait_exit(60), 0) << run.output();
  const std::string summary = test::read_text((dir / "run/summary.json").string());
  const std::string slave = test::read_text((dir / "run/slave.json").string());
  // The intruder wrote for 3 s and its writer matched the slave's reader...
  const auto r = test::result_of(intruder.output());
  EXPECT_EQ(r.count("writer") ? r.at("writer") : 0, 1) << intruder.output();
  EXPECT_GE(r.count("matched_w") ? r.at("matched_w") : 0, 1) << intruder.output();
  EXPECT_GT(r.count("written") ? r.at("written") : 0, 1000) << intruder.output();
  // Its reader keeps the newest sample (KEEP_LAST 1) and is taken once a tick, so of the 3000
  // forged ones most are overwritten by the relay's before they reach the input: 57 and 186
  // did in two runs here. Those that did were refused, and counted.
  EXPECT_GE(test::json_number(slave, "commands_refused_implausible"), 1) << slave;
  // ... and not one of its commands was in force at the slave.
  for (double seq : test::csv_column((dir / "run/slave.csv").string(), "command_seq")) {
    ASSERT_LT(seq, 1e12);
  }
  // Whether the loop stayed bounded is the machine's timing too: the paper's loop diverges
  // on a machine that does not keep 1 kHz, forged commands or none.
  TETHER_SKIP_IF_OVERLOADED(summary);
  EXPECT_NE(summary.find("\"diverged\": false"), std::string::npos) << summary;
  // As good as the same deployment in the lockstep simulator, as an undisturbed run is.
  const runtime::Deployment d = test::paper_deployment({"duration_s=8"});
  runtime::LockstepExecutor exec(d);
  const runtime::SimResult sim = exec.run();
  const double rms = test::json_number(summary, "rms_xm_minus_xs_m");
  EXPECT_LT(rms, 1.5 * sim.metrics.xm_minus_xs.rms() + 2e-4) << "run " << rms;
}

}  // namespace
}  // namespace tether
