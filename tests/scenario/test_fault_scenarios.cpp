// Every relay fault in the lockstep simulator, on the soak deployment: the loop stays bounded,
// no command is ever non-finite, each device's command in force never goes back in sequence,
// and the faults did act. Also the repeating operator cycle and the loader's fault errors.
#include <gtest/gtest.h>

#include <cmath>

#include "operator/operator.h"
#include "runtime/config/deployment_loader.h"
#include "runtime/sim/lockstep_executor.h"
#include "support/paper.h"

namespace tether {
namespace {

const char* const kAllFaults =
    "relay.faults=[{at: 2, kind: loss, duration: 2, probability: 0.3},"
    " {at: 4.5, kind: burst_loss, duration: 2, burst_s: 0.05, every_s: 0.5},"
    " {at: 7, kind: duplicate, duration: 2, probability: 0.5},"
    " {at: 9.5, kind: reorder, duration: 2, probability: 0.3, by_s: 0.004},"
    " {at: 12, kind: spike, duration: 2, factor: 3},"
    " {at: 15, kind: fast_fall, peak_s: 0.1, rate: 2},"
    " {at: 17, kind: blackout, duration: 0.5},"
    " {at: 25, kind: reorder, duration: 3, probability: 0.3, by_s: 0.004}]";

TEST(FaultScenarios, EveryRelayFaultInLockstepStaysBoundedAndInOrder) {
  const runtime::Deployment d = runtime::load_deployment(test::source_path("deployment/soak.yaml"),
                                                         {"duration_s=40", kAllFaults});
  runtime::LockstepExecutor exec(d);
  const double* ms = test::signal_of(exec, "master", "command_seq");
  const double* ss = test::signal_of(exec, "slave", "command_seq");
  double master_seq = 0, slave_seq = 0;
  long non_finite = 0, backwards = 0;
  const runtime::SimResult r = exec.run([&](const runtime::RecordRow& row) {
    if (!std::isfinite(row.get("f_cm")) || !std::isfinite(row.get("f_cs"))) ++non_finite;
    if (*ms < master_seq || *ss < slave_seq) ++backwards;
    master_seq = *ms;
    slave_seq = *ss;
  });
  EXPECT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_EQ(non_finite, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_GT(r.rejected_out_of_order, 100u);  // reordering and duplicates were refused
  EXPECT_GT(r.stamp_non_monotonic, 0u);      // the fast fall: m clamped monotonic
  EXPECT_LT(r.metrics.xm_minus_xs.rms(), 0.01);
  EXPECT_LT(r.metrics.xm_minus_xs.max(), 0.05);
}

TEST(FaultScenarios, SameFaultsSameRunBitForBit) {
  const runtime::Deployment d = runtime::load_deployment(test::source_path("deployment/soak.yaml"),
                                                         {"duration_s=30", kAllFaults});
  std::vector<double> a, b;
  runtime::LockstepExecutor(d).run(
      [&](const runtime::RecordRow& row) { a.push_back(row.get("x_s")); });
  runtime::LockstepExecutor(d).run(
      [&](const runtime::RecordRow& row) { b.push_back(row.get("x_s")); });
  EXPECT_EQ(a, b);
}

TEST(OperatorCycle, RepeatsWithoutAJump) {
  const runtime::Deployment d =
      runtime::load_deployment(test::source_path("deployment/soak.yaml"), {});
  const Operator op(test::operator_params(d), 1);
  ASSERT_EQ(test::operator_params(d).repeat_s, 40.0);
  for (double t : {0.0, 3.3, 21.7, 29.0, 39.999}) {
    EXPECT_NEAR(op.intent_at(t), op.intent_at(t + 40.0), 1e-12) << t;
    EXPECT_NEAR(op.intent_at(t), op.intent_at(t + 3600.0), 1e-9) << t;
  }
  EXPECT_NEAR(op.intent_at(39.9999), op.intent_at(40.0), 1e-6);
  EXPECT_GT(op.intent_at(30.0), 3.0);  // the push in contact
  EXPECT_LT(op.intent_at(42.0), 0.0);  // free motion again
}

void expect_error(const std::vector<std::string>& overrides, const std::string& fragment) {
  try {
    runtime::load_deployment(test::source_path("deployment/soak.yaml"), overrides);
    ADD_FAILURE() << "accepted; expected " << fragment;
  } catch (const runtime::DeploymentError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(OperatorCycle, RejectsACycleThatWouldJump) {
  expect_error({"operator.repeat_s=35"}, "operator.repeat_s: must be >= the last knot's time");
  expect_error({"operator.intent=[[0, -0.3], [10, 1]]", "operator.repeat_s=20"},
               "operator.repeat_s: needs the last knot's force (1 N) equal to the first's");
}

TEST(RelayFaultLoader, ErrorsNameTheFaultAndKey) {
  expect_error({"relay.faults=[{at: 1, kind: lose, duration: 1}]"},
               "relay.faults[0].kind: must be one of loss, burst_loss");
  expect_error({"relay.faults=[{at: 1, kind: loss, duration: 1}]"},
               "relay.faults[0].probability: is required");
  expect_error({"relay.faults=[{at: 39, kind: blackout, duration: 2}]"},
               "relay.faults[0].at: the fault (39 s to 41 s) ends after the end of the run (40 s)");
  expect_error({"relay.faults=[{at: 1, kind: spike, duration: 1, factor: 3, probability: 1}]"},
               "relay.faults[0].probability: unknown key");
  expect_error({"relay.faults=[{at: 1, kind: fast_fall, peak_s: 0.1, rate: 0.5}]"},
               "relay.faults[0].rate: must be >= 1");
  expect_error({"relay.faults=[{at: 1, kind: blackout, duration: 1, channels: [up]}]"},
               "relay.faults[0].channels[0]: must be one of command_to_slave");
}

}  // namespace
}  // namespace tether
