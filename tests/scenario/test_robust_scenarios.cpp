// The robust profile against the bounds of issue #7, in the lockstep simulator: the paper's
// scenario, contact at the longest delay, and two real round-trip traces. Each test also
// checks that the scenario is hard for Table I gains, so a bound cannot pass because the
// scenario became easy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "runtime/sim/lockstep_executor.h"
#include "support/paper.h"

namespace tether {
namespace {

runtime::SimResult simulate(const std::string& file, const std::vector<std::string>& sets = {}) {
  const runtime::Deployment d = runtime::load_deployment(test::source_path(file), sets);
  runtime::LockstepExecutor exec(d);
  return exec.run();
}

// Table I on the same scenario: the paper's gains, no schedule, period clock.
const std::vector<std::string> kTableOne = {"controller.profile=paper",
                                            "controller.omega=[-50, -50]",
                                            "controller.upsilon=[-50, -50, -50, -50, -50, -50]",
                                            "controller.p=[10, 10, 10, 10, 10, 10]",
                                            "controller.lambda=10",
                                            "controller.gamma=[20, 20, 0.2, 60, 3.0e6, 2.0e4, 0.1]",
                                            "controller.theta_min=[0, 0.5, 0.3, -20, 0, 0.5, 0.5]",
                                            "controller.theta_max=[30, 30, 1.0, 20, 3000, 50, 1.0]",
                                            "controller.theta_init=[6.25, 2.5, 0.625, 0, 0, 1, 1]"};

TEST(RobustProfile, PaperScenarioTracksWithinThePaperBounds) {
  const runtime::SimResult r = simulate(
      "deployment/paper.yaml", {"controller.profile=robust", "controller.delay_model=measured"});
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_LE(r.metrics.xm_minus_xs.rms(), 0.0033);
  EXPECT_LE(r.metrics.fh_minus_fe.rms(), 0.05);
}

TEST(RobustProfile, ContactAtTheLongestDelayIsBoundedAndSettles) {
  const runtime::SimResult r = simulate("deployment/contact-at-max-delay.yaml");
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_NEAR(r.metrics.first_contact_s, 20.1, 0.2);
  EXPECT_LE(r.metrics.xm_minus_xs.max(), 0.1);
  EXPECT_LE(r.metrics.fh_minus_fe.rms(), 0.5);
  EXPECT_GT(r.metrics.fh_minus_fe_steady.count(), 8000);  // the windows are in contact
  EXPECT_LE(r.metrics.fh_minus_fe_steady.rms(), 0.05);
}

TEST(RobustProfile, ContactAtTheLongestDelayChattersWithTableOneGains) {
  const runtime::SimResult r = simulate("deployment/contact-at-max-delay.yaml", kTableOne);
  ASSERT_FALSE(r.diverged);
  EXPECT_GT(r.metrics.fh_minus_fe.rms(), 0.5);
}

class RobustOnTrace : public ::testing::TestWithParam<const char*> {};

TEST_P(RobustOnTrace, StaysBoundedAndHoldsSteadyContact) {
  const runtime::SimResult r = simulate(std::string("deployment/") + GetParam());
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_NEAR(r.simulated_s, 40.0, 1e-9);
  EXPECT_LE(r.metrics.xm_minus_xs.max(), 0.1);
  EXPECT_GT(r.metrics.fh_minus_fe_steady.count(), 8000);
  EXPECT_LE(r.metrics.fh_minus_fe_steady.rms(), 0.1);
  // The trace really stalls the stamps (dd/dt >= 1): the case the paper leaves open.
  EXPECT_GT(r.controller_held, 1000u);
}

TEST_P(RobustOnTrace, TableOneGainsMissTheSteadyContactBound) {
  const runtime::SimResult r = simulate(std::string("deployment/") + GetParam(), kTableOne);
  EXPECT_TRUE(r.diverged || r.metrics.fh_minus_fe_steady.rms() > 0.1);
}

INSTANTIATE_TEST_SUITE_P(RealTraces, RobustOnTrace,
                         ::testing::Values("trace-wifi-city.yaml", "trace-fibre-repeater.yaml"));

TEST(RobustProfile, PaperProfileIgnoresTheRobustDefaults) {
  // profile: paper must stay exactly Table I: the schedule and the sample clock are off, so a
  // robust key that is absent changes nothing, and paper.yaml reproduces its reference run.
  const runtime::SimResult a = simulate("deployment/paper.yaml", {"duration_s=3"});
  const runtime::SimResult b = simulate(
      "deployment/paper.yaml",
      {"duration_s=3", "controller.sample_clock=false", "controller.schedule.enabled=false"});
  EXPECT_EQ(a.metrics.xm_minus_xs.rms(), b.metrics.xm_minus_xs.rms());
  EXPECT_EQ(a.metrics.xm_minus_xt.max(), b.metrics.xm_minus_xt.max());
}

// The sweep of docs/results/robust-comparison.md (tools/compare.py --sweep): contact at the
// longest delay with the delay's phase stepped over 0 ... pi in 8 steps (delay at contact
// 0 ... 0.2 s), then constant round trips of 0 ... 500 ms. Its claim is that every run stays
// bounded: none diverges, each runs to its end. Table I diverges or chatters on the hard ones
// (ContactAtTheLongestDelayChattersWithTableOneGains, RobustOnTrace).
struct SweepPoint {
  const char* name;
  std::string set;
};

std::vector<SweepPoint> sweep_points() {
  std::vector<SweepPoint> v;
  static const char* phases[] = {"Phase0of7", "Phase1of7", "Phase2of7", "Phase3of7",
                                 "Phase4of7", "Phase5of7", "Phase6of7", "Phase7of7"};
  for (int i = 0; i < 8; ++i) {
    char set[96];
    std::snprintf(set, sizeof set, "relay.round_trip.cosine.phase=%.15f", M_PI * i / 7);
    v.push_back({phases[i], set});
  }
  static const char* constants[] = {"Constant0ms",   "Constant50ms",  "Constant100ms",
                                    "Constant150ms", "Constant200ms", "Constant250ms",
                                    "Constant300ms", "Constant350ms", "Constant400ms",
                                    "Constant450ms", "Constant500ms"};
  for (int ms = 0; ms <= 500; ms += 50) {
    char set[96];
    std::snprintf(set, sizeof set, "relay={round_trip: {constant: %g}, split: 0.5}", ms / 1000.0);
    v.push_back({constants[ms / 50], set});
  }
  return v;
}

class RobustSweep : public ::testing::TestWithParam<SweepPoint> {};

TEST_P(RobustSweep, StaysBoundedToTheEnd) {
  const runtime::SimResult r = simulate("deployment/contact-at-max-delay.yaml", {GetParam().set});
  ASSERT_FALSE(r.diverged) << GetParam().set << ": " << r.divergence_reason;
  const runtime::Deployment d =
      runtime::load_deployment(test::source_path("deployment/contact-at-max-delay.yaml"), {});
  EXPECT_NEAR(r.simulated_s, d.duration_s, 1e-9);
  // It reached the wall: the run is the contact the sweep is about.
  EXPECT_GT(r.metrics.first_contact_s, 0.0);
}

INSTANTIATE_TEST_SUITE_P(DelayPhaseAndConstantDelays, RobustSweep,
                         ::testing::ValuesIn(sweep_points()),
                         [](const ::testing::TestParamInfo<SweepPoint>& p) {
                           return std::string(p.param.name);
                         });

}  // namespace
}  // namespace tether
