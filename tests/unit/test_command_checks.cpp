// A device refuses commands its controller cannot have sent (common/device_integrator.h),
// security on or off: one forged packet with a huge sequence number must not lock the real
// controller out as "older", nor make the device apply its force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/device_integrator.h"

namespace tether {
namespace {

constexpr double kTs = 1e-3;

struct Feed {
  DeviceIntegrator dev{1, {}, {}, 1e-4, 0.0};
  explicit Feed(double limit_n = 0.0) { dev.set_checks({kTs, 0.1, 1.0, limit_n}); }
  // The controller's command k (sent at k Ts, f_cs = f), arriving at `at`.
  void give(std::uint64_t seq, double sent_at, double f, double at) {
    DeliveredCommand c;
    c.sample.seq = seq;
    c.sample.sent_at = sent_at;
    c.sample.f_cs[0] = f;
    c.header.arrival = at;
    dev.advance(
        at, &c, 1, [](const CommandSample& s) -> const AxisValues& { return s.f_cs; },
        [](double, const model::AxisState*, const double* f, double* a) { a[0] = f[0]; });
  }
};

TEST(CommandChecks, GenuineCommandsThroughAVaryingDelayAreAllApplied) {
  Feed f;
  // 20 s of commands through a one-way delay of 0.05 - 0.05 cos(2 pi t / 20), including its
  // fastest fall, and a 2 s outage of the relay (nothing arrives, then the next ones do).
  for (long k = 0; k < 20000; ++k) {
    const double t = static_cast<double>(k) * kTs;
    if (t > 8.0 && t < 10.0) continue;
    const double tau = 0.05 - 0.05 * std::cos(2.0 * M_PI * t / 20.0);
    f.give(static_cast<std::uint64_t>(k), t, 1.0, t + tau + 1e-6);
  }
  EXPECT_EQ(f.dev.refused_implausible(), 0u);
  EXPECT_EQ(f.dev.rejected_out_of_order(), 0u);
  EXPECT_EQ(f.dev.in_force().seq, 19999u);
}

TEST(CommandChecks, AForgedSequenceNumberFromTheFutureIsRefusedAndTheRealOnesGoOn) {
  Feed f;
  f.give(1000, 1.0, 1.0, 1.01);
  f.give(1ULL << 40, 1.0, 5.0, 1.011);  // the forged one of the intrusion test: 2^40, 5 N
  EXPECT_EQ(f.dev.refused_implausible(), 1u);
  EXPECT_EQ(f.dev.in_force().seq, 1000u);
  EXPECT_EQ(f.dev.in_force().force[0], 1.0);
  f.give(1001, 1.001, 1.0, 1.012);  // the controller's next: applied, not "older"
  EXPECT_EQ(f.dev.in_force().seq, 1001u);
  EXPECT_EQ(f.dev.rejected_out_of_order(), 0u);
}

TEST(CommandChecks, AJumpBeyondTheArrivalGapAStaleSendStampAndAnExcessiveForceAreRefused) {
  Feed f(50.0);
  f.give(1000, 1.0, 1.0, 2.5);  // in force, after 1.5 s in the network
  // A number 2.5 s on, 0.95 s of arrivals later: the delay would have to have fallen by
  // 1.55 s, more than the 1 s allowed (the number alone is no further ahead than the clock).
  f.give(3500, 3.5, 1.0, 3.45);
  // A newer number with a send stamp not newer than the echo it would replace.
  f.give(1002, 1.0, 1.0, 3.46);
  // A force beyond the bound, and one that is not a number.
  f.give(1003, 1.003, 60.0, 3.47);
  f.give(1004, 1.004, std::numeric_limits<double>::quiet_NaN(), 3.48);
  // A send stamp claiming the future (the number itself plausible).
  f.give(1005, 3.7, 1.0, 3.49);
  EXPECT_EQ(f.dev.refused_implausible(), 5u);
  EXPECT_EQ(f.dev.in_force().seq, 1000u);
  f.give(1006, 1.006, -50.0, 3.5);  // genuine, at the force bound: applied
  EXPECT_EQ(f.dev.in_force().seq, 1006u);
  EXPECT_EQ(f.dev.in_force().force[0], -50.0);
}

// At the input: the forged sample is dropped before it can be the newest, so the genuine
// ones stay fresh (and the guarded input does not go stale), whatever arrival its header
// claims.
TEST(CommandChecks, TheInputDropsAForgedCommandBeforeItCountsAsNewest) {
  const CommandChecks checks{kTs, 0.1, 1.0, 0.0};
  fw::In<CommandSample> in("command", fw::InputPolicy::guard(), "");
  in.filter(&command_from_the_past, &checks);
  const auto give = [&](std::uint64_t seq, double sent_at, double arrival) {
    CommandSample c;
    c.seq = seq;
    c.sent_at = sent_at;
    in.deliver(c, fw::SampleHeader{0, false, arrival});
  };
  in.begin_tick(2.0);
  give(1990, 1.99, 1.995);
  give(1ULL << 40, 1.99, 2.0);   // a number from the future
  give(1ULL << 40, 1.99, 1e12);  // the same, its header claiming a far later arrival
  give(1992, 5.0, 2.0);          // a send stamp from the future
  ASSERT_NE(in.newest(), nullptr);
  EXPECT_EQ(in.newest()->seq, 1990u);
  EXPECT_EQ(in.filtered(), 3u);
  EXPECT_EQ(in.arrived(), 1u);
  in.begin_tick(2.001);
  give(1993, 1.993, 2.001);  // the controller's next: fresh, the newest
  EXPECT_TRUE(in.fresh());
  EXPECT_EQ(in.newest()->seq, 1993u);
}

TEST(CommandChecks, WithoutAPeriodNothingIsChecked) {
  DeviceIntegrator dev(1, {}, {}, 1e-4, 0.0);
  DeliveredCommand c;
  c.sample.seq = 1ULL << 40;
  c.header.arrival = 0.5;
  dev.advance(
      0.5, &c, 1, [](const CommandSample& s) -> const AxisValues& { return s.f_cs; },
      [](double, const model::AxisState*, const double*, double* a) { a[0] = 0.0; });
  EXPECT_EQ(dev.in_force().seq, 1ULL << 40);
  EXPECT_EQ(dev.refused_implausible(), 0u);
}

}  // namespace
}  // namespace tether
