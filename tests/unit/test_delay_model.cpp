// The controller's own measurement of m(t) from echoed stamps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/delay_model.h"

namespace tether::model {
namespace {

constexpr double kTs = 1e-3;

// An echo for a sample taken at p under a command sent at sent and applied at applied.
CommandEcho echo(double p, double sent, double applied) {
  return {p, sent, applied};
}

TEST(RoundTripEstimator, SubSampleStampGivesSendTimePlusTimeSinceTheCommandStartedActing) {
  RoundTripEstimator est(kTs, StampResolution::kSubSample);
  // Command sent at 1.000 s acted from 1.0304 s; the sample was taken at 1.0311 s and
  // reached the controller at 1.062 s.
  EXPECT_NEAR(est.update(1.062, echo(1.0311, 1.000, 1.0304)), 1.0007, 1e-12);
  EXPECT_NEAR(est.round_trip(1.062), 0.0613, 1e-12);
}

TEST(RoundTripEstimator, QuantizedStampIsTheSendTime) {
  RoundTripEstimator est(kTs, StampResolution::kQuantized);
  EXPECT_DOUBLE_EQ(est.update(1.062, echo(1.0311, 1.000, 1.0304)), 1.000);
}

TEST(RoundTripEstimator, NonMonotonicStampsAreClampedAndCounted) {
  RoundTripEstimator est(kTs, StampResolution::kQuantized);
  est.update(0.100, echo(0.0, 0.050, 0.0));
  // A reordered (older) sample: m would go back by 10 ms.
  EXPECT_DOUBLE_EQ(est.update(0.101, echo(0.0, 0.040, 0.0)), 0.050);
  EXPECT_EQ(est.counters().non_monotonic, 1u);
  EXPECT_DOUBLE_EQ(est.update(0.102, echo(0.0, 0.052, 0.0)), 0.052);
  EXPECT_EQ(est.counters().non_monotonic, 1u);
}

TEST(RoundTripEstimator, DelayRisingFasterThanTimeIsClampedCountedAndNeverNaN) {
  // dd/dt = 1.5: m(t) = t - d(t) falls; the model must hold m, count, and stay finite.
  RoundTripEstimator est(kTs, StampResolution::kQuantized);
  double previous = -1.0;
  for (int k = 0; k < 200; ++k) {
    const double t = 1.0 + k * kTs;
    const double d = 0.1 + 1.5 * k * kTs;
    const double m = est.update(t, echo(0.0, t - d, 0.0));
    ASSERT_TRUE(std::isfinite(m));
    ASSERT_GE(m, previous);
    previous = m;
  }
  EXPECT_EQ(est.counters().non_monotonic, 199u);
  EXPECT_TRUE(std::isfinite(est.rate()));
  EXPECT_GE(est.rate(), 1.0 - 1e-12);  // the measured dd/dt shows the violation: margin <= 0
}

TEST(RoundTripEstimator, NaNAndFutureStampsNeverReachTheController) {
  RoundTripEstimator est(kTs, StampResolution::kSubSample);
  est.update(0.5, echo(0.49, 0.45, 0.48));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isfinite(est.update(0.501, echo(nan, 0.45, 0.48))));
  EXPECT_EQ(est.counters().invalid, 1u);
  EXPECT_LE(est.update(0.502, echo(0.0, 0.9, 0.0)), 0.502);  // a stamp from the future
  EXPECT_EQ(est.counters().from_future, 1u);
}

TEST(RoundTripEstimator, HoldKeepsMDuringAGap) {
  RoundTripEstimator est(kTs, StampResolution::kQuantized);
  est.update(0.2, echo(0.0, 0.15, 0.0));
  EXPECT_DOUBLE_EQ(est.hold(0.201), 0.15);
  EXPECT_EQ(est.counters().held, 1u);
  EXPECT_NEAR(est.round_trip(0.201), 0.051, 1e-12);
}

TEST(RoundTripEstimator, PastQInvertsMeasuredMAndMatchesTheCosine) {
  // Feed exact m(t) = t - d(t) of the paper's cosine; q on the past must invert it.
  auto d = [](double t) { return 0.1 - 0.1 * std::cos(M_PI * t / 10.0); };
  auto ddot = [](double t) { return 0.01 * M_PI * std::sin(M_PI * t / 10.0); };
  RoundTripEstimator est(kTs, StampResolution::kQuantized, 2048);
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * kTs;
    est.update(t, echo(0.0, t - d(t), 0.0));
  }
  for (double t = 4.5; t < 5.9; t += 0.0173) {
    const double s = t - d(t);
    EXPECT_NEAR(est.past_q(s), t, 1e-7);
    EXPECT_NEAR(est.past_qdot(s), 1.0 / (1.0 - ddot(t)), 1e-4);
  }
  EXPECT_NEAR(est.rate(), ddot(6.0), 1e-4);
  EXPECT_TRUE(std::isnan(est.past_q(100.0)));
}

}  // namespace
}  // namespace tether::model
