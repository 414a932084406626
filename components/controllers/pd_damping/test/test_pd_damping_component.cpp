// controller/pd-damping as a host steps it: the side it drives, the command a given pair of
// samples gives, numbering, and safe mode.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/pd_damping/pd_damping_params.h"
#include "support/component_harness.h"

namespace tether::controllers {
namespace {

using test::device;
using test::Harness;

PdDampingParams params(const char* side) {
  PdDampingParams p;
  p.side = side;
  p.stiffness = 200.0;
  p.max_delay_s = 0.1;
  p.damping_margin = 1.5;  // B = 1.5 * sqrt(200) = 21.2132 N s/m
  return p;
}
const double kB = 1.5 * std::sqrt(200.0);

TEST(PdDampingComponent, DeclaresItsPortsPhaseAndDamping) {
  Harness<PdDampingParams> h("controller/pd-damping", params("master"));
  ASSERT_NE(h.setup().find_input("local"), nullptr);
  ASSERT_NE(h.setup().find_input("remote"), nullptr);
  EXPECT_TRUE(h.setup().find_input("local")->policy().safe_when_stale);  // guard()
  EXPECT_TRUE(h.setup().find_input("remote")->policy().safe_when_stale);
  EXPECT_DOUBLE_EQ(h.setup().phase(), 0.5);
  EXPECT_DOUBLE_EQ(h.signal("damping"), kB);
}

TEST(PdDampingComponent, AMasterSideInstanceFillsOnlyFcm) {
  Harness<PdDampingParams> h("controller/pd-damping", params("master"));
  h.begin_tick(0.2);
  h.give("local", device(0.01, 0.1, 0.5), 0.2);
  h.give("remote", device(-0.02, 0.3, 2.0), 0.2);  // its velocity and force play no part
  const CommandSample c = h.step(200);
  EXPECT_DOUBLE_EQ(c.f_cm[0], -200.0 * 0.03 - kB * 0.1);
  EXPECT_EQ(c.f_cs[0], 0.0);
  EXPECT_EQ(c.seq, 200u);
  EXPECT_DOUBLE_EQ(c.sent_at, 0.2);
  EXPECT_DOUBLE_EQ(h.signal("force"), c.f_cm[0]);
  EXPECT_DOUBLE_EQ(h.signal("error"), 0.03);
}

TEST(PdDampingComponent, ASlaveSideInstanceFillsOnlyFcs) {
  Harness<PdDampingParams> h("controller/pd-damping", params("slave"));
  h.begin_tick(0.0);
  h.give("local", device(-0.02, -0.1, 1.0), 0.0);  // the slave, behind the master
  h.give("remote", device(0.01, 0.0, 0.0), 0.0);
  const CommandSample c = h.step(7);
  EXPECT_DOUBLE_EQ(c.f_cs[0], 200.0 * 0.03 + kB * 0.1);
  EXPECT_EQ(c.f_cm[0], 0.0);
  EXPECT_EQ(c.seq, 7u);
}

TEST(PdDampingComponent, SaturatesAtItsParameter) {
  PdDampingParams p = params("slave");
  p.max_force_n = 2.0;
  Harness<PdDampingParams> h("controller/pd-damping", p);
  h.begin_tick(0.0);
  h.give("local", device(-0.02, -0.1, 1.0), 0.0);
  h.give("remote", device(0.01, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(h.step(0).f_cs[0], 2.0);  // 8.1 N unsaturated
}

TEST(PdDampingComponent, SafeModeCommandsNothingButStillNumbers) {
  Harness<PdDampingParams> h("controller/pd-damping", params("master"));
  h.begin_tick(0.0);
  h.give("local", device(0.01, 0.1, 0.5), 0.0);
  h.give("remote", device(-0.02, 0.0, 0.0), 0.0);
  ASSERT_NE(h.step(3).f_cm[0], 0.0);
  h.begin_tick(0.004);
  const CommandSample c = h.step(4, /*safe=*/true);
  EXPECT_EQ(c.f_cm[0], 0.0);
  EXPECT_EQ(c.f_cs[0], 0.0);
  EXPECT_EQ(h.signal("force"), 0.0);
  EXPECT_EQ(c.seq, 4u);
}

TEST(PdDampingComponent, CommandsNothingBeforeTheOtherSideIsHeard) {
  // The first delay: no spring to a position never received (not to x = 0).
  Harness<PdDampingParams> h("controller/pd-damping", params("master"));
  h.begin_tick(0.0);
  h.give("local", device(0.01, 0.1, 0.5), 0.0);
  const CommandSample c = h.step(0);
  EXPECT_EQ(c.f_cm[0], 0.0);
  EXPECT_EQ(c.seq, 0u);
}

TEST(PdDampingComponent, SpringsToTheNewestRemotePositionNotTheLastToArrive) {
  Harness<PdDampingParams> h("controller/pd-damping", params("master"));
  h.begin_tick(0.0);
  h.give("local", device(0.0, 0.0, 0.0, 0.010), 0.0);
  h.give("remote", device(0.01, 0.0, 0.0, 0.010), 0.0);
  h.give("remote", device(0.05, 0.0, 0.0, 0.009), 0.0);  // older, arrives later
  EXPECT_DOUBLE_EQ(h.step(10).f_cm[0], 2.0);             // 200 * 0.01
}

}  // namespace
}  // namespace tether::controllers
