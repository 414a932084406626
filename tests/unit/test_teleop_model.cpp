// The 6-state model must be the physical equations (1)-(7) rewritten, for any parameters.
#include <gtest/gtest.h>

#include <random>

#include "model/teleop_model.h"

namespace tether::model {
namespace {

struct Physical {
  KnownDynamics known;
  UnknownDynamics unknown;
};

Physical random_physical(std::mt19937& rng) {
  std::uniform_real_distribution<double> mass(0.2, 3.0), damp(0.0, 20.0), stiff(0.0, 2000.0),
      scale(0.5, 2.0), force(-5.0, 5.0);
  Physical p;
  p.known.master = {mass(rng), damp(rng), stiff(rng) / 100.0};
  p.known.slave = {mass(rng), damp(rng), stiff(rng) / 100.0};
  p.known.tool = {mass(rng), damp(rng), stiff(rng) / 100.0};
  p.known.alpha_p = scale(rng);
  p.known.alpha_f = scale(rng);
  p.unknown.arm = {mass(rng), damp(rng), stiff(rng) / 100.0};
  p.unknown.environment = {mass(rng), damp(rng), stiff(rng)};
  p.unknown.fh_star = force(rng);
  return p;
}

// X' computed straight from the physical equations, with the forces f_h (2) and f_e (5)
// and the tool driven by them (7).
Vec6 physical_derivative(const Physical& p, const Vec6& X, const Vec2& u) {
  const KnownDynamics& k = p.known;
  const UnknownDynamics& un = p.unknown;
  const double ap = k.alpha_p, af = k.alpha_f;
  const double xs = X(0), vs = X(1);
  const double xm = ap * xs - X(2), vm = ap * vs - X(3);
  const double xt = xm - X(4), vt = vm - X(5);
  const double fcs = u(0), fcm = u(1);
  const double M1 = k.master.mass + un.arm.mass;
  const double am = (fcm + un.fh_star - (k.master.damping + un.arm.damping) * vm -
                     (k.master.stiffness + un.arm.stiffness) * xm) /
                    M1;
  const double M2 = k.slave.mass + un.environment.mass;
  const double as = (fcs - (k.slave.damping + un.environment.damping) * vs -
                     (k.slave.stiffness + un.environment.stiffness) * xs) /
                    M2;
  const double fh = un.fh_star - (un.arm.mass * am + un.arm.damping * vm + un.arm.stiffness * xm);
  const double fe =
      un.environment.mass * as + un.environment.damping * vs + un.environment.stiffness * xs;
  const double at = (fh - af * fe - k.tool.damping * vt - k.tool.stiffness * xt) / k.tool.mass;
  Vec6 d;
  d << vs, as, ap * vs - vm, ap * as - am, vm - vt, am - at;
  return d;
}

TEST(TeleopModel, MatricesReproduceThePhysicalEquationsForRandomParameters) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Physical p = random_physical(rng);
    const TeleopModel model(p.known);
    Mat6 A;
    Mat62 B;
    Vec6 b;
    model.build(true_theta(p.known, p.unknown), A, B, b);
    const Vec6 X = Vec6::NullaryExpr([&] { return 0.05 * n(rng); });
    const Vec2 u = Vec2::NullaryExpr([&] { return n(rng); });
    const Vec6 expected = physical_derivative(p, X, u);
    const Vec6 got = A * X + B * u + b;
    EXPECT_LE((got - expected).cwiseAbs().maxCoeff(),
              1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()))
        << "trial " << trial;
  }
}

TEST(TeleopModel, RegressorIsLinearInTheParameters) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Physical p = random_physical(rng);
    const TeleopModel model(p.known);
    const Theta th = Theta::NullaryExpr([&] { return n(rng); });
    const Vec6 X = Vec6::NullaryExpr([&] { return n(rng); });
    const Vec2 u = Vec2::NullaryExpr([&] { return n(rng); });
    Mat6 A;
    Mat62 B;
    Vec6 b;
    model.build(th, A, B, b);
    const Vec6 lhs = A * X + B * u + b;
    const Vec6 rhs = model.A0() * X + model.B0() * u + model.regressor(X, u) * th;
    EXPECT_LE((lhs - rhs).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + lhs.cwiseAbs().maxCoeff()));
  }
}

TEST(TeleopModel, TableOneContactMatricesMatchTheSpec) {
  KnownDynamics k;
  k.master = {1, 1, 0};
  k.slave = {1, 1, 0};
  k.tool = {1, 1, 1};
  UnknownDynamics u;
  u.arm = {0.35, 5, 5};
  u.environment = {0, 10, 1000};
  u.fh_star = 1.35;
  const TeleopModel model(k);
  Mat6 A;
  Mat62 B;
  Vec6 b;
  model.build(true_theta(k, u), A, B, b);
  Vec6 row2, row4, row6;
  row2 << -1000, -11, 0, 0, 0, 0;
  row4 << -996.296, -6.5556, -3.7037, -4.4444, 0, 0;
  row6 << 1001, 10, -1, 0, -1, -1;
  EXPECT_LE((A.row(1).transpose() - row2).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((A.row(3).transpose() - row4).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LE((A.row(5).transpose() - row6).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(B(3, 0), 1.0, 1e-12);
  EXPECT_NEAR(B(3, 1), -0.74074, 1e-5);
  EXPECT_NEAR(B(5, 0), 0.0, 1e-12);
  EXPECT_NEAR(B(5, 1), 1.0, 1e-12);
  EXPECT_NEAR(b(3), -1.0, 1e-12);  // -fh*/1.35
}

}  // namespace
}  // namespace tether::model
