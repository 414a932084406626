#include <gtest/gtest.h>

#include "model/projection.h"

namespace tether::model {
namespace {

TEST(Projection, KeepsEstimateWithinBounds) {
  const Theta lo = Theta::Constant(-1.0), hi = Theta::Constant(2.0);
  Theta th = Theta::Zero();
  for (int i = 0; i < 100; ++i) th = project_step(th, Theta::Constant(0.37), lo, hi);
  EXPECT_EQ(th, hi);
  for (int i = 0; i < 100; ++i) th = project_step(th, Theta::Constant(-0.91), lo, hi);
  EXPECT_EQ(th, lo);
}

TEST(Projection, LetsAnEstimateAtABoundMoveBackInward) {
  // The paper's literal (45) freezes a parameter at its bound; the directional projection
  // stops only the outward component.
  const Theta lo = Theta::Zero(), hi = Theta::Ones();
  Theta th = hi;
  Theta step = Theta::Zero();
  step(2) = -0.25;
  step(4) = 0.5;  // outward: stays at the bound
  th = project_step(th, step, lo, hi);
  EXPECT_DOUBLE_EQ(th(2), 0.75);
  EXPECT_DOUBLE_EQ(th(4), 1.0);
  Theta at_lo = lo;
  Theta in = Theta::Constant(0.1);
  EXPECT_EQ(project_step(at_lo, in, lo, hi), Theta::Constant(0.1));
}

}  // namespace
}  // namespace tether::model
