#include "../support/same_bits.h"
#include "model/delay_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

namespace tether::model {
namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;

TEST(ConstantDelay, HasFixedValueAndZeroRate) {
  const ConstantDelay d(0.25);
  EXPECT_EQ(d.value(-3), 0.25);
  EXPECT_EQ(d.value(1e6), 0.25);
  EXPECT_EQ(d.rate(5), 0.0);
  EXPECT_EQ(d.describe(), "constant 0.25 s");
}

TEST(ConstantDelay, RejectsNegativeOrNonFiniteDelay) {
  EXPECT_THROW(ConstantDelay(-0.1), std::invalid_argument);
  EXPECT_THROW(ConstantDelay(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(CosineDelay, MatchesClosedFormValueAndRate) {
  const double mean = 0.3, amplitude = 0.2, period = 7.0, phase = 0.4;
  const CosineDelay d(mean, amplitude, period, phase);
  for (double t : {0.0, 0.9, 3.5, 6.99, 12.0}) {
    const double angle = 2 * kPi * t / period + phase;
    EXPECT_NEAR(d.value(t), mean - amplitude * std::cos(angle), 1e-15) << "t=" << t;
    EXPECT_NEAR(d.rate(t), amplitude * 2 * kPi / period * std::sin(angle), 1e-15) << "t=" << t;
  }
}

TEST(CosineDelay, PaperProfileStartsAtZeroAndPeaksAtHalfPeriod) {
  const CosineDelay d(0.1, 0.1, 20, 0);
  EXPECT_NEAR(d.value(0), 0.0, 1e-17);
  EXPECT_NEAR(d.value(10), 0.2, 1e-15);
  EXPECT_NEAR(d.rate(5), 0.01 * kPi, 1e-15);
}

TEST(CosineDelay, RejectsParametersThatWouldMakeTheDelayNegative) {
  EXPECT_THROW(CosineDelay(0.1, 0.2, 20, 0), std::invalid_argument);
  EXPECT_THROW(CosineDelay(0.1, -0.2, 20, 0), std::invalid_argument);
  EXPECT_THROW(CosineDelay(0.1, 0.1, 0, 0), std::invalid_argument);
}

TEST(SampleExtremes, PaperCosineOverFortySecondsHasMaxRatePiOverHundred) {
  const CosineDelay d(0.1, 0.1, 20, 0);
  const ProfileExtremes x = sample_extremes(d, 0, 40, 1e-3);
  EXPECT_NEAR(x.min_value, 0.0, 1e-15);
  EXPECT_NEAR(x.max_value, 0.2, 1e-15);
  EXPECT_NEAR(x.max_rate, 0.01 * kPi, 1e-12);
  EXPECT_NEAR(x.t_at_max_rate, 5.0, 1e-9);  // first of the two peaks, at t = 5 and t = 25
}

// Counts its samples; periodic with the period given (0: not known to repeat).
class CountingCosine final : public DelayProfile {
 public:
  explicit CountingCosine(double period) : cosine_(0.1, 0.1, 20, 0.3), period_(period) {}
  double value(double t) const noexcept override {
    ++calls;
    return cosine_.value(t);
  }
  double rate(double t) const noexcept override { return cosine_.rate(t); }
  std::string describe() const override { return "counting"; }
  double period_s() const noexcept override { return period_; }
  mutable long calls = 0;

 private:
  CosineDelay cosine_;
  double period_;
};

TEST(SampleExtremes, PeriodicProfileSamplesOnePeriodWithTheSameExtremesAsTheWholeHour) {
  const CountingCosine whole(0.0);
  const CountingCosine periodic(20.0);
  const ProfileExtremes a = sample_extremes(whole, 0, 3600, 1e-3);
  const ProfileExtremes b = sample_extremes(periodic, 0, 3600, 1e-3);
  EXPECT_EQ(whole.calls, 3'600'001);
  EXPECT_LE(periodic.calls, 20'002);  // one period, its end and t1
  EXPECT_NEAR(b.min_value, a.min_value, 1e-15);
  EXPECT_NEAR(b.max_value, a.max_value, 1e-15);
  EXPECT_NEAR(b.max_rate, a.max_rate, 1e-15);
  EXPECT_NEAR(b.t_at_max_rate, a.t_at_max_rate, 1e-9);
}

TEST(SampleExtremes, PeriodThatIsNotAWholeNumberOfStepsSamplesEverything) {
  const CountingCosine periodic(20.0005);
  sample_extremes(periodic, 0, 100, 1e-3);
  EXPECT_EQ(periodic.calls, 100'001);
}

TEST(SampleExtremes, ScaledAndLoopedTraceProfilesAreKnownToRepeat) {
  const auto cosine = std::make_shared<CosineDelay>(0.1, 0.1, 20, 0);
  EXPECT_EQ(ScaledDelay(cosine, 0.5).period_s(), 20.0);
  EXPECT_NEAR(TraceDelay({0.1, 0.2, 0.3}, 0.0, true).period_s(), 0.6, 1e-15);
  EXPECT_EQ(TraceDelay({0.1, 0.2, 0.3}, 0.0, false).period_s(), 0.0);
  EXPECT_EQ(ExpressionDelay(Expression::compile("0.1")).period_s(), 0.0);
}

TEST(SampleExtremes, IncludesBothEndpointsEvenWhenStepDoesNotDivideTheSpan) {
  const ExpressionDelay d(Expression::compile("t"));
  const ProfileExtremes x = sample_extremes(d, 1.0, 2.05, 0.1);
  EXPECT_EQ(x.min_value, 1.0);
  EXPECT_EQ(x.max_value, 2.05);
}

TEST(SampleExtremes, NaNSampleFailsARateCheck) {
  const ExpressionDelay d(Expression::compile("sqrt(t)"));
  const ProfileExtremes x = sample_extremes(d, -1, 1, 0.5);
  EXPECT_FALSE(x.max_rate < 1.0);
  EXPECT_EQ(x.t_at_max_rate, -1.0);
  EXPECT_TRUE(std::isnan(x.min_value));
}

TEST(SampleExtremes, RejectsBadStepOrInterval) {
  const ConstantDelay d(0.1);
  EXPECT_THROW(sample_extremes(d, 0, 1, 0), std::invalid_argument);
  EXPECT_THROW(sample_extremes(d, 1, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(sample_extremes(d, 0, 1e12, 1e-3), std::invalid_argument);
}

TEST(ExpressionDelay, MatchesCosineDelayItDescribes) {
  const CosineDelay cosine(0.1, 0.1, 20, 0);
  const ExpressionDelay expression(Expression::compile("0.1-0.1*cos(pi*t/10)"));
  for (double t = 0; t <= 40; t += 0.37) {
    EXPECT_NEAR(expression.value(t), cosine.value(t), 1e-15) << "t=" << t;
    EXPECT_NEAR(expression.rate(t), cosine.rate(t), 1e-15) << "t=" << t;
  }
  EXPECT_EQ(expression.describe(), "expression 0.1-0.1*cos(pi*t/10) s");
}

// Samples at t = 0, 0.1, 0.3, 0.6 with values 0.1, 0.2, 0.3, 0.1.
std::vector<double> small_trace() {
  return {0.1, 0.2, 0.3, 0.1};
}

TEST(TraceDelay, InterpolatesLinearlyBetweenSamplesPlacedAtCumulativeRtt) {
  const TraceDelay d(small_trace(), 0, false);
  EXPECT_DOUBLE_EQ(d.value(0.0), 0.1);
  EXPECT_DOUBLE_EQ(d.value(0.05), 0.15);
  EXPECT_DOUBLE_EQ(d.value(0.1), 0.2);
  EXPECT_DOUBLE_EQ(d.value(0.2), 0.25);
  EXPECT_DOUBLE_EQ(d.value(0.45), 0.2);
  EXPECT_DOUBLE_EQ(d.rate(0.05), 1.0);
  EXPECT_DOUBLE_EQ(d.rate(0.2), 0.5);
  EXPECT_DOUBLE_EQ(d.rate(0.45), -2.0 / 3.0);
}

TEST(TraceDelay, RateAtASampleIsTheSlopeOfTheFollowingSegment) {
  const TraceDelay d(small_trace(), 0, false);
  EXPECT_DOUBLE_EQ(d.rate(0.1), 0.5);
  EXPECT_DOUBLE_EQ(d.rate(0.0), 1.0);
}

TEST(TraceDelay, HoldsEndValuesOutsideTheTraceWhenNotLooping) {
  const TraceDelay d(small_trace(), 0, false);
  EXPECT_DOUBLE_EQ(d.value(0.6), 0.1);
  EXPECT_DOUBLE_EQ(d.value(100), 0.1);
  EXPECT_EQ(d.rate(100), 0.0);
  EXPECT_DOUBLE_EQ(d.value(-1), 0.1);
  EXPECT_EQ(d.rate(-1), 0.0);
}

TEST(TraceDelay, LoopsWithPeriodOfTotalRttClosingBackToFirstSample) {
  const TraceDelay d(small_trace(), 0, true);
  // One lap lasts 0.7 s: the last sample at 0.6 ramps back to the first value by 0.7.
  EXPECT_DOUBLE_EQ(d.value(0.65), 0.1);
  EXPECT_DOUBLE_EQ(d.value(0.7), 0.1);
  EXPECT_DOUBLE_EQ(d.value(0.75), 0.15);
  EXPECT_DOUBLE_EQ(d.rate(0.75), 1.0);
  EXPECT_NEAR(d.value(7.0 + 0.2), 0.25, 1e-12);
  EXPECT_NEAR(d.value(-0.5), 0.25, 1e-12);  // -0.5 wraps to 0.2
}

TEST(TraceDelay, LoopIsContinuousAcrossTheWrap) {
  const TraceDelay d(std::vector<double>{0.05, 0.08, 0.3}, 0, true);  // first != last
  const double period = 0.05 + 0.08 + 0.3;
  EXPECT_NEAR(d.value(period - 1e-9), d.value(period + 1e-9), 1e-6);
  EXPECT_NEAR(d.value(3 * period - 1e-9), d.value(3 * period + 1e-9), 1e-6);
}

TEST(TraceDelay, OffsetShiftsTheTraceEarlier) {
  const TraceDelay shifted(small_trace(), 0.1, false);
  const TraceDelay plain(small_trace(), 0, false);
  for (double t : {0.0, 0.05, 0.2, 0.4}) {
    EXPECT_DOUBLE_EQ(shifted.value(t), plain.value(t + 0.1)) << "t=" << t;
    EXPECT_DOUBLE_EQ(shifted.rate(t), plain.rate(t + 0.1)) << "t=" << t;
  }
}

TEST(TraceDelay, SkipsZeroLengthSegmentsFromZeroRtt) {
  const TraceDelay d(std::vector<double>{0.0, 0.2, 0.4}, 0, false);  // t = 0, 0, 0.2
  EXPECT_DOUBLE_EQ(d.value(0.0), 0.2);
  EXPECT_DOUBLE_EQ(d.value(0.1), 0.3);
  EXPECT_TRUE(std::isfinite(d.rate(0.0)));
}

TEST(TraceDelay, SingleSampleIsConstant) {
  const TraceDelay held(std::vector<double>{0.04}, 0, false);
  const TraceDelay looped(std::vector<double>{0.04}, 0, true);
  for (double t : {-1.0, 0.0, 0.03, 5.0}) {
    EXPECT_EQ(held.value(t), 0.04);
    EXPECT_DOUBLE_EQ(looped.value(t), 0.04);
    EXPECT_EQ(looped.rate(t), 0.0);
  }
}

TEST(TraceDelay, RejectsEmptyNegativeOrNonFiniteSamples) {
  EXPECT_THROW(TraceDelay({}, 0, false), std::invalid_argument);
  EXPECT_THROW(TraceDelay({0.1, -0.01}, 0, false), std::invalid_argument);
  EXPECT_THROW(TraceDelay({0.1, std::numeric_limits<double>::infinity()}, 0, false),
               std::invalid_argument);
}

TEST(TraceDelay, DescribesSampleCountAndMode) {
  EXPECT_EQ(TraceDelay(small_trace(), 0, true).describe(),
            "trace of 4 RTT samples over 0.7 s, offset 0 s, looping");
}

TEST(ScaledDelay, ScalesValueAndRate) {
  const auto round_trip = std::make_shared<CosineDelay>(0.1, 0.1, 20, 0);
  const ScaledDelay one_way(round_trip, 0.5);
  for (double t : {0.0, 3.0, 11.0}) {
    EXPECT_DOUBLE_EQ(one_way.value(t), 0.5 * round_trip->value(t));
    EXPECT_DOUBLE_EQ(one_way.rate(t), 0.5 * round_trip->rate(t));
  }
  EXPECT_EQ(ScaledDelay(std::make_shared<ConstantDelay>(0.2), 0.5).describe(),
            "0.5 x (constant 0.2 s)");
}

TEST(ScaledDelay, RejectsNullInnerOrNegativeFactor) {
  EXPECT_THROW(ScaledDelay(nullptr, 0.5), std::invalid_argument);
  EXPECT_THROW(ScaledDelay(std::make_shared<ConstantDelay>(0.2), -1), std::invalid_argument);
}

}  // namespace
}  // namespace tether::model

namespace tether::model {
namespace {

// value_rate() is what the relay's arrival and the known delay's Newton steps call: it must be
// value() and rate() to the bit, or the simulator's recordings would change with it.
void expect_value_rate_is_value_and_rate(const DelayProfile& d, double t0, double t1) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(t0, t1);
  for (int i = 0; i < 200000; ++i) {
    const double t = u(rng);
    double v = 0.0, r = 0.0;
    d.value_rate(t, v, r);
    const double value = d.value(t);
    ASSERT_EQ(test::bits(v), test::bits(value)) << d.describe() << " at " << t;
    const double rate = d.rate(t);
    ASSERT_EQ(test::bits(r), test::bits(rate)) << d.describe() << " at " << t;
  }
}

TEST(DelayProfile, ValueRateIsValueAndRateBitForBit) {
  auto paper = std::make_shared<CosineDelay>(0.1, 0.1, 20.0, 0.0);
  expect_value_rate_is_value_and_rate(*paper, 0.0, 40.0);
  expect_value_rate_is_value_and_rate(*paper, 0.0, 86400.0);  // a day of a soak
  expect_value_rate_is_value_and_rate(CosineDelay(0.3, 0.25, 0.7, 1.3), -5.0, 1e6);
  expect_value_rate_is_value_and_rate(ScaledDelay(paper, 0.5), 0.0, 40.0);
  expect_value_rate_is_value_and_rate(ScaledDelay(paper, 0.37), 0.0, 3600.0);
  expect_value_rate_is_value_and_rate(ConstantDelay(0.02), 0.0, 40.0);
  expect_value_rate_is_value_and_rate(ExpressionDelay(Expression::compile("0.1+0.05*sin(3*t)")),
                                      0.0, 40.0);
}

}  // namespace
}  // namespace tether::model
