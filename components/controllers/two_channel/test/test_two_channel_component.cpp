// The two kinds as a host steps them: what they declare, the command a given pair of samples
// gives, numbering, and safe mode.
#include <gtest/gtest.h>

#include "controllers/two_channel/two_channel_params.h"
#include "support/component_harness.h"

namespace tether::controllers {
namespace {

using test::device;
using test::Harness;

TEST(PositionForceComponent, DeclaresThePortsPhaseAndBoundedSignals) {
  Harness<PositionForceParams> h("controller/position-force", PositionForceParams{});
  EXPECT_NE(h.setup().find_input("master"), nullptr);
  EXPECT_NE(h.setup().find_input("slave"), nullptr);
  EXPECT_TRUE(h.setup().find_input("master")->policy().safe_when_stale);  // guard()
  EXPECT_NE(h.setup().find_output("command"), nullptr);
  EXPECT_DOUBLE_EQ(h.setup().phase(), 0.5);
  int limited = 0;
  for (const auto& s : h.setup().signals()) {
    if (s.limit == fw::SignalLimit::kCommand) ++limited;
  }
  EXPECT_EQ(limited, 2) << "f_cs and f_cm are under the divergence bound";
}

TEST(PositionForceComponent, APairOfSamplesGivesTheHandComputedCommand) {
  Harness<PositionForceParams> h("controller/position-force", PositionForceParams{});
  h.begin_tick(0.123);
  h.give("master", device(0.01, 0.1, 0.7), 0.123);
  h.give("slave", device(-0.02, 0.05, 3.0), 0.123);
  const CommandSample c = h.step(123);
  EXPECT_DOUBLE_EQ(c.f_cs[0], 7.0);  // 200 * 0.03 + 20 * 0.05
  EXPECT_DOUBLE_EQ(c.f_cm[0], -3.0);
  EXPECT_EQ(c.seq, 123u);  // numbered by the tick
  EXPECT_DOUBLE_EQ(c.sent_at, 0.123);
  EXPECT_DOUBLE_EQ(h.signal("f_cs"), 7.0);
  EXPECT_DOUBLE_EQ(h.signal("error"), 0.03);
}

TEST(PositionPositionComponent, APairOfSamplesGivesTheHandComputedCommand) {
  PositionPositionParams p;
  p.kp = 100.0;
  p.kd = 10.0;
  Harness<PositionPositionParams> h("controller/position-position", p);
  h.begin_tick(0.0);
  h.give("master", device(0.01, 0.1, 0.7), 0.0);
  h.give("slave", device(-0.02, 0.05, 3.0), 0.0);
  const CommandSample c = h.step(0);
  EXPECT_DOUBLE_EQ(c.f_cs[0], 3.5);  // 100 * 0.03 + 10 * 0.05
  EXPECT_DOUBLE_EQ(c.f_cm[0], -3.5);
}

TEST(PositionForceComponent, SaturatesAtItsParameter) {
  PositionForceParams p;
  p.max_force_n = 5.0;
  Harness<PositionForceParams> h("controller/position-force", p);
  h.begin_tick(0.0);
  h.give("master", device(0.01, 0.1, 0.7), 0.0);
  h.give("slave", device(-0.02, 0.05, 30.0), 0.0);
  const CommandSample c = h.step(0);
  EXPECT_DOUBLE_EQ(c.f_cs[0], 5.0);   // 7 N unsaturated
  EXPECT_DOUBLE_EQ(c.f_cm[0], -5.0);  // -30 N unsaturated
}

TEST(PositionForceComponent, SafeModeCommandsNothingButStillNumbers) {
  Harness<PositionForceParams> h("controller/position-force", PositionForceParams{});
  h.begin_tick(0.0);
  h.give("master", device(0.01, 0.1, 0.7), 0.0);
  h.give("slave", device(-0.02, 0.05, 3.0), 0.0);
  ASSERT_NE(h.step(40).f_cs[0], 0.0);
  h.begin_tick(0.041);
  const CommandSample c = h.step(41, /*safe=*/true);
  EXPECT_EQ(c.f_cs[0], 0.0);
  EXPECT_EQ(c.f_cm[0], 0.0);
  EXPECT_EQ(h.signal("f_cs"), 0.0);
  EXPECT_EQ(c.seq, 41u);
}

TEST(PositionForceComponent, CommandsNothingUntilBothSidesHaveSpoken) {
  Harness<PositionForceParams> h("controller/position-force", PositionForceParams{});
  h.begin_tick(0.0);
  h.give("master", device(0.01, 0.1, 0.7), 0.0);
  const CommandSample c = h.step(0);
  EXPECT_EQ(c.f_cs[0], 0.0);
  EXPECT_EQ(c.f_cm[0], 0.0);
  EXPECT_EQ(c.seq, 0u);
}

TEST(PositionForceComponent, UsesTheNewestSampleNotTheLastToArrive) {
  // The relay may reorder: a late sample older than one taken must not drive the slave.
  Harness<PositionForceParams> h("controller/position-force", PositionForceParams{});
  h.begin_tick(0.0);
  h.give("slave", device(0.0, 0.0, 0.0, 0.010), 0.0);
  h.give("master", device(0.01, 0.0, 0.0, 0.010), 0.0);
  h.give("master", device(0.05, 0.0, 0.0, 0.009), 0.0);  // older stamp, arrives later
  EXPECT_DOUBLE_EQ(h.step(10).f_cs[0], 2.0);             // 200 * 0.01
}

}  // namespace
}  // namespace tether::controllers
