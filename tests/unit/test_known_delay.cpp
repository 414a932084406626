// m, q and dq/dt of the known split delay against the paper's cosine in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../support/same_bits.h"
#include "model/delay_profile.h"
#include "model/known_delay.h"

namespace tether::model {
namespace {

double d(double t) {
  return 0.1 - 0.1 * std::cos(M_PI * t / 10.0);
}
double ddot(double t) {
  return 0.01 * M_PI * std::sin(M_PI * t / 10.0);
}

KnownDelay paper_split() {
  auto rt = std::make_shared<CosineDelay>(0.1, 0.1, 20.0, 0.0);
  return KnownDelay(std::make_shared<ScaledDelay>(rt, 0.5), std::make_shared<ScaledDelay>(rt, 0.5));
}

TEST(KnownDelay, MAndItsRateMatchTheClosedFormOfTheSplitCosine) {
  const KnownDelay kd = paper_split();
  for (double t = 0.0; t <= 40.0; t += 0.0137) {
    const double p = t - d(t) / 2.0;
    EXPECT_NEAR(kd.m(t), p - d(p) / 2.0, 1e-13);
    EXPECT_NEAR(kd.mdot(t), (1.0 - ddot(p) / 2.0) * (1.0 - ddot(t) / 2.0), 1e-14);
  }
}

TEST(KnownDelay, QInvertsMAndItsRateIsTheReciprocalOfMdotAtQ) {
  const KnownDelay kd = paper_split();
  double lo = 10.0, hi = 0.0;
  for (double s = 0.0; s <= 40.0; s += 0.0071) {
    const double q = kd.q(s);
    EXPECT_NEAR(kd.m(q), s, 1e-13);
    const double qd = kd.qdot(s);
    // A central difference of q confirms the slope.
    const double h = 1e-5;
    EXPECT_NEAR(qd, (kd.q(s + h) - kd.q(s - h)) / (2 * h), 1e-7);
    lo = std::min(lo, qd);
    hi = std::max(hi, qd);
  }
  // dq/dt in [0.970, 1.032] for this profile (docs/design/controller-math.md, "Delay functions").
  EXPECT_GT(lo, 0.969);
  EXPECT_LT(hi, 1.033);
}

TEST(KnownDelay, EffectiveRoundTripDiffersFromDByAtMostAboutOneMillisecond) {
  const KnownDelay kd = paper_split();
  double worst = 0.0;
  for (double t = 0.0; t <= 40.0; t += 0.001) worst = std::max(worst, std::abs(t - kd.m(t) - d(t)));
  EXPECT_LT(worst, 1.04e-3);  // 1.03 ms (docs/design/controller-math.md, "Split delays")
  EXPECT_GT(worst, 0.9e-3);
}

TEST(KnownDelay, ArrivalSolvesTheArrivalIndexedDelay) {
  const CosineDelay tau(0.05, 0.05, 20.0, 0.0);
  for (double s = 0.0; s < 40.0; s += 0.37) {
    const double a = KnownDelay::arrival(tau, s);
    EXPECT_NEAR(a - tau.value(a), s, 1e-12);
    EXPECT_GE(a, s);
  }
}

}  // namespace
}  // namespace tether::model

namespace tether::model {
namespace {

// The forms q() and arrival() had before each profile was evaluated once per iterate (with
// value_rate()): the simulator's recordings depend on their results to the bit.
double reference_q(const KnownDelay& kd, double s) {
  double x = s + kd.tau1().value(s) + kd.tau2().value(s);
  for (int i = 0; i < 30; ++i) {
    const double f = kd.m(x) - s;
    if (std::abs(f) < 1e-14) break;
    const double df = kd.mdot(x);
    if (!(df > 0.0)) break;
    x -= f / df;
  }
  return x;
}

double reference_arrival(const DelayProfile& tau, double s) {
  double lo = s;
  double a = s + tau.value(s);
  double hi = a;
  for (int i = 0; i < 60 && hi - tau.value(hi) - s < 0.0; ++i) hi = s + tau.value(hi) + 1e-3;
  for (int i = 0; i < 50; ++i) {
    const double g = a - tau.value(a) - s;
    if (std::abs(g) < 1e-13) return a;
    if (g < 0.0)
      lo = a;
    else
      hi = a;
    const double dg = 1.0 - tau.rate(a);
    double next = dg > 1e-6 ? a - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    a = next;
  }
  return a;
}

TEST(KnownDelay, QAndArrivalGiveTheBitsOfTheirPlainForms) {
  const KnownDelay kd = paper_split();
  // A round trip whose rate exceeds 1 in places: arrival's bracket and bisection steps.
  const auto steep = std::make_shared<ExpressionDelay>(Expression::compile("0.1+0.09*sin(15*t)"));
  const KnownDelay steep_split(std::make_shared<ScaledDelay>(steep, 0.5),
                               std::make_shared<ScaledDelay>(steep, 0.5));
  std::size_t compared = 0;
  for (double s = 0.0; s <= 40.0; s += 0.00037) {
    for (const KnownDelay* k : {&kd, &steep_split}) {
      const double q = k->q(s), q_ref = reference_q(*k, s);
      ASSERT_EQ(test::bits(q), test::bits(q_ref)) << "q at " << s;
      const double a = KnownDelay::arrival(k->tau1(), s);
      const double a_ref = reference_arrival(k->tau1(), s);
      ASSERT_EQ(test::bits(a), test::bits(a_ref)) << "arrival at " << s;
      ++compared;
    }
    const double a = KnownDelay::arrival(*steep, s), a_ref = reference_arrival(*steep, s);
    ASSERT_EQ(test::bits(a), test::bits(a_ref)) << "steep arrival at " << s;
  }
  EXPECT_GT(compared, 200000u);
}

}  // namespace
}  // namespace tether::model
