// Each relay fault on the delay channels themselves (no DDS): fed one command per
// millisecond, what comes out shows the fault, and only within its window.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "../support/relay_fault.h"
#include "common/device_integrator.h"
#include "common/param_error.h"
#include "framework/channel_queue.h"
#include "framework/faults.h"
#include "model/delay_profile.h"

namespace tether {
namespace {

using fw::FaultKind;
using fw::RelayFault;

constexpr double kTs = 1e-3;
constexpr double kTau = 0.02;  // one way, constant

struct Out {
  std::uint64_t seq;
  double sent;
  double arrival;
};

// The shorthand's four channels: 0 command_to_slave, 1 command_to_master, 2 and 3 the
// measurements. Commands enter 0 and 1 as a relay's would; what reaches the slave is returned.
struct Relay {
  Relay(const std::vector<RelayFault>& faults, std::uint64_t seed)
      : injector(faults, seed, 4), to_slave(4096), to_master(4096) {
    auto tau = std::make_shared<model::ConstantDelay>(kTau);
    for (std::size_t i = 0; i < 4; ++i)
      channels.emplace_back("c" + std::to_string(i), tau, i, &injector);
  }
  fw::FaultInjector injector;
  std::vector<fw::DelayChannel> channels;
  fw::ChannelQueue<CommandSample> to_slave;
  fw::ChannelQueue<CommandSample> to_master;
};

// Runs 0..until_s with one command per tick; returns every delivery to the slave, in order.
std::vector<Out> run(const std::vector<RelayFault>& faults, double until_s = 3.0,
                     std::uint64_t seed = 1, fw::FaultCounters* counters = nullptr) {
  Relay relay(faults, seed);
  std::vector<Out> out;
  const auto n = static_cast<long>(std::llround(until_s / kTs));
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * kTs;
    relay.to_slave.release(t, [&](const fw::ChannelQueue<CommandSample>::Held& h) {
      out.push_back({h.sample.seq, h.sample.sent_at, h.egress});
    });
    relay.to_master.release(t, [](const auto&) {});
    CommandSample c;
    c.seq = static_cast<std::uint64_t>(k);
    c.sent_at = t;
    relay.to_slave.enter(relay.channels[0], c, {k, false, t}, t);
    relay.to_master.enter(relay.channels[1], c, {k, false, t}, t);
  }
  if (counters) *counters = relay.injector.counters();
  return out;
}

using test::fault;

std::size_t sent_in(const std::vector<Out>& out, double a, double b) {
  std::size_t n = 0;
  for (const Out& o : out) n += o.sent >= a - 1e-9 && o.sent < b - 1e-9 ? 1 : 0;
  return n;
}

TEST(RelayFaults, NoFaultDeliversEverySampleOnceInOrderAfterTau) {
  const auto out = run({});
  ASSERT_EQ(out.size(), 2981u);  // sent by 2.980 s arrive by 3.0 s
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].seq, i);
    EXPECT_NEAR(out[i].arrival - out[i].sent, kTau, 1e-9);
  }
}

TEST(RelayFaults, RandomLossDropsAboutItsProbabilityOnlyInItsWindow) {
  RelayFault f = fault(FaultKind::kLoss, 1.0, 1.0);
  f.probability = 0.3;
  fw::FaultCounters counters;
  const auto out = run({f}, 3.0, 1, &counters);
  EXPECT_EQ(sent_in(out, 0.0, 1.0), 1000u);
  EXPECT_NEAR(static_cast<double>(sent_in(out, 1.0, 2.0)), 700.0, 50.0);
  EXPECT_EQ(sent_in(out, 2.0, 2.98), 980u);
  // The counter covers both command channels (each drawn on its own).
  EXPECT_NEAR(static_cast<double>(counters.lost), 600.0, 70.0);
}

TEST(RelayFaults, BurstLossDropsExactlyTheBursts) {
  RelayFault f = fault(FaultKind::kBurstLoss, 1.0, 1.0);
  f.burst_s = 0.05;
  f.every_s = 0.25;
  const auto out = run({f});
  EXPECT_EQ(sent_in(out, 1.0, 2.0), 1000u - 4 * 50);
  for (const Out& o : out) {
    if (o.sent >= 1.0 && o.sent < 2.0) {
      EXPECT_GE(std::fmod(o.sent - 1.0 + 1e-9, 0.25), 0.05 - 1e-6) << o.sent;
    }
  }
}

TEST(RelayFaults, DuplicatesArriveTwiceTheCopyLater) {
  RelayFault f = fault(FaultKind::kDuplicate, 1.0, 1.0);
  f.probability = 0.5;
  f.after_s = 0.002;
  const auto out = run({f});
  std::vector<int> times(4000, 0);
  std::vector<double> first(4000, -1.0);
  std::size_t twice = 0;
  for (const Out& o : out) {
    if (++times[o.seq] == 2) {
      ++twice;
      EXPECT_NEAR(o.arrival - first[o.seq], 0.002, 1e-9);
      EXPECT_GE(o.sent, 1.0 - 1e-9);
      EXPECT_LT(o.sent, 2.0);
    } else {
      first[o.seq] = o.arrival;
    }
  }
  EXPECT_NEAR(static_cast<double>(twice), 500.0, 50.0);
}

// Reordered samples overtaken by later ones: the device applies each at most once and never
// goes back to an older command than the one in force.
TEST(RelayFaults, ReorderingIsRefusedByTheDevice) {
  RelayFault f = fault(FaultKind::kReorder, 1.0, 1.0);
  f.probability = 0.3;
  f.by_s = 0.004;
  const auto out = run({f});
  std::size_t inversions = 0;
  for (std::size_t i = 1; i < out.size(); ++i) inversions += out[i].seq < out[i - 1].seq ? 1 : 0;
  EXPECT_GT(inversions, 200u);
  DeviceIntegrator dev(1, {}, {}, 1e-4, 0.0);
  std::uint64_t in_force = 0;
  for (const Out& o : out) {
    DeliveredCommand c;
    c.sample.seq = o.seq;
    c.header.arrival = o.arrival;
    dev.advance(
        o.arrival, &c, 1, [](const CommandSample& s) -> const AxisValues& { return s.f_cs; },
        [](double, const model::AxisState*, const double*, double* a) { a[0] = 0.0; });
    EXPECT_GE(dev.in_force().seq, in_force);
    in_force = dev.in_force().seq;
  }
  EXPECT_GT(dev.rejected_out_of_order(), 200u);
}

TEST(RelayFaults, SpikeMultipliesTheDelayAndLeavesAGapAtItsOnset) {
  RelayFault f = fault(FaultKind::kSpike, 1.0, 0.5);
  f.factor = 4.0;
  const auto out = run({f});
  double gap = 0.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double delay = out[i].arrival - out[i].sent;
    const bool in = out[i].sent >= 1.0 && out[i].sent < 1.5;
    EXPECT_NEAR(delay, in ? 4 * kTau : kTau, 1e-9) << out[i].sent;
    if (i > 0) gap = std::max(gap, out[i].arrival - out[i - 1].arrival);
  }
  EXPECT_NEAR(gap, 3 * kTau + kTs, 1e-9);  // nothing arrives while the delay jumps up
}

// The delay falls faster than time: later samples overtake earlier ones (dd/dt >= 1 in the
// arrival-time convention), and the device keeps only the newest.
TEST(RelayFaults, FastFallMakesLaterSamplesOvertake) {
  RelayFault f = fault(FaultKind::kFastFall, 1.0, 0.0);
  f.peak_s = 0.1;
  f.rise_rate = 0.5;
  f.rate = 2.0;
  f.duration_s = f.peak_s / f.rise_rate + f.peak_s / f.rate;
  EXPECT_NEAR(f.fast_fall_extra(1.2), 0.1, 1e-12);
  EXPECT_NEAR(f.fast_fall_extra(1.225), 0.05, 1e-12);
  EXPECT_EQ(f.fast_fall_extra(1.26), 0.0);
  const auto out = run({f});
  std::size_t inversions = 0;
  for (std::size_t i = 1; i < out.size(); ++i) inversions += out[i].seq < out[i - 1].seq ? 1 : 0;
  EXPECT_GT(inversions, 40u);
  EXPECT_EQ(out.size(), 2981u);  // nothing lost, only reordered
}

TEST(RelayFaults, BlackoutDeliversNothingInItsWindowByArrival) {
  const auto out = run({fault(FaultKind::kBlackout, 1.0, 0.5)});
  for (const Out& o : out) EXPECT_TRUE(o.arrival < 1.0 || o.arrival >= 1.5) << o.arrival;
  EXPECT_EQ(out.size(), 2981u - 500);
}

TEST(RelayFaults, ChannelsSelectWhereTheFaultActs) {
  RelayFault f = fault(FaultKind::kBlackout, 1.0, 0.5);
  f.channels = 1u << 1;               // command_to_master
  EXPECT_EQ(run({f}).size(), 2981u);  // the slave's channel is untouched
}

TEST(RelayFaults, SameSeedSameDecisionsOtherSeedOthers) {
  RelayFault f = fault(FaultKind::kLoss, 0.5, 2.0);
  f.probability = 0.5;
  const auto a = run({f}, 3.0, 7);
  const auto b = run({f}, 3.0, 7);
  const auto c = run({f}, 3.0, 8);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].seq, b[i].seq);
  bool differ = a.size() != c.size();
  for (std::size_t i = 0; !differ && i < a.size(); ++i) differ = a[i].seq != c[i].seq;
  EXPECT_TRUE(differ);
}

// A distributed relay can miss a sample (the network lost it, or the relay was descheduled past
// the next one): every decision on the samples it did receive must stay what it is in lockstep.
TEST(RelayFaults, ADecisionDependsOnItsSampleAloneNotOnThoseMissedBefore) {
  RelayFault loss = fault(FaultKind::kLoss, 0.5, 2.0);
  loss.probability = 0.4;
  RelayFault dup = fault(FaultKind::kDuplicate, 1.0, 1.5);
  dup.probability = 0.5;
  const auto delivered = [&](long skip_every) {
    Relay relay({loss, dup}, 3);
    std::vector<std::pair<std::uint64_t, double>> out;
    for (long k = 0; k <= 3000; ++k) {
      const double t = static_cast<double>(k) * kTs;
      relay.to_slave.release(t, [&](const fw::ChannelQueue<CommandSample>::Held& h) {
        out.emplace_back(h.sample.seq, h.egress);
      });
      if (skip_every > 0 && k % skip_every == 0) continue;  // never reached the relay
      CommandSample c;
      c.seq = static_cast<std::uint64_t>(k);
      relay.to_slave.enter(relay.channels[0], c, {k, false, t}, t);
    }
    return out;
  };
  const auto all = delivered(0);
  const auto some = delivered(7);
  std::vector<std::pair<std::uint64_t, double>> expected;
  for (const auto& o : all) {
    if (o.first % 7 != 0) expected.push_back(o);
  }
  EXPECT_EQ(some, expected);  // the same samples lost, the same ones twice, at the same times
  EXPECT_LT(some.size(), all.size());
}

TEST(RelayFaults, ValidationNamesTheKey) {
  const auto key_of = [](RelayFault f) {
    try {
      f.validate();
    } catch (const ParamError& e) {
      return e.key();
    }
    return std::string("valid");
  };
  RelayFault f = fault(FaultKind::kLoss, 1.0, 1.0);
  f.probability = 1.5;
  EXPECT_EQ(key_of(f), "probability");
  f = fault(FaultKind::kSpike, 1.0, 1.0);
  f.factor = 1.0;
  EXPECT_EQ(key_of(f), "factor");
  f = fault(FaultKind::kFastFall, 1.0, 0.0);
  f.peak_s = 0.1;
  f.rate = 0.9;
  EXPECT_EQ(key_of(f), "rate");
  f = fault(FaultKind::kBurstLoss, 1.0, 1.0);
  f.every_s = 0.1;
  f.burst_s = 0.2;
  EXPECT_EQ(key_of(f), "burst_s");
  f = fault(FaultKind::kBlackout, 1.0, 0.0);
  EXPECT_EQ(key_of(f), "duration");
}

}  // namespace
}  // namespace tether
