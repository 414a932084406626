// More axes than one: the devices' joint integration, the walls' contact law, the per-axis
// parameters and their errors, and the controller's cores sharing the one link's round trip.
// Where N axes must reproduce one axis, the comparison is bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/device_params.h"
#include "controller/controller.h"
#include "environment/environment.h"
#include "model/device_dynamics.h"
#include "operator/operator.h"
#include "support/moving_plant.h"
#include "support/paper.h"
#include "support/same_bits.h"

namespace tether {
namespace {

using model::AxesState;
using model::AxisState;
using test::bits;

TEST(MultiAxisRk4, DecoupledAxesStepExactlyAsOneAxisEach) {
  // Axis i: a different mass-spring-damper under a time-varying force. rk4_step_axes must give
  // each axis the bits rk4_step gives it alone.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 5;
  AxesState s{};
  std::array<double, model::kMaxAxes> k{}, b{};
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = {u(rng), u(rng)};
    k[i] = 100.0 * (1.5 + u(rng));
    b[i] = 2.0 + u(rng);
  }
  AxesState alone = s;
  double t = 0.0;
  const double h = 1e-4;
  for (int step = 0; step < 2000; ++step, t += h) {
    model::rk4_step_axes(s.data(), n, t, h, [&](double tt, const AxisState* x, double* a) {
      for (std::size_t i = 0; i < n; ++i)
        a[i] = std::sin(tt * (1.0 + i)) - k[i] * x[i].x - b[i] * x[i].v;
    });
    for (std::size_t i = 0; i < n; ++i) {
      alone[i] = model::rk4_step(alone[i], t, h, [&](double tt, const AxisState& x) {
        return std::sin(tt * (1.0 + i)) - k[i] * x.x - b[i] * x.v;
      });
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(bits(s[i].x), bits(alone[i].x)) << "axis " << i;
    EXPECT_EQ(bits(s[i].v), bits(alone[i].v)) << "axis " << i;
  }
}

model::Walls walls_of(const EnvironmentParams& p, std::size_t axes) {
  p.validate(axes);
  return p.walls(axes);
}

TEST(Walls, ThePapersWallIsThePapersLawBitForBit) {
  EnvironmentParams p;  // no wall: or box: the paper's wall at x = 0
  const model::Walls w = walls_of(p, 1);
  ASSERT_EQ(w.count, 1u);
  for (double x : {-0.05, -0.0, 0.0, 1e-9, 0.003, 0.02}) {
    for (double v : {-0.4, -0.0, 0.0, 0.01, 0.3}) {
      const AxisState s{x, v};
      double fe = -1.0;
      model::contact_forces(w, 1, &s, &fe);
      const double paper = x > 0.0 ? std::max(0.0, 1000.0 * x + 10.0 * v) : 0.0;
      EXPECT_EQ(bits(fe), bits(paper)) << "x " << x << " v " << v;
    }
  }
}

TEST(Walls, AnObliqueWallPushesAlongItsNormalOnly) {
  EnvironmentParams p;
  p.wall_normal = {1.0, 1.0, 0.0};
  p.wall_offset = 0.01;
  const model::Walls w = walls_of(p, 3);
  AxesState s{};
  s[0] = {0.02, 0.0};
  s[1] = {0.0, 0.0};
  s[2] = {0.5, 0.0};  // along the wall: no force from it
  std::array<double, 3> fe{};
  model::contact_forces(w, 3, s.data(), fe.data());
  const double pen = 0.02 / std::sqrt(2.0) - 0.01;
  ASSERT_GT(pen, 0.0);
  EXPECT_NEAR(fe[0], 1000.0 * pen / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(fe[1], fe[0], 1e-15) << "along the normal: x and y alike";
  EXPECT_EQ(fe[2], 0.0);
  EXPECT_NEAR(std::hypot(fe[0], fe[1], fe[2]), 1000.0 * pen, 1e-12) << "f_n along the normal";
  s[0].x = 0.01;  // n . x = 0.0071 < offset: outside
  model::contact_forces(w, 3, s.data(), fe.data());
  EXPECT_EQ(fe[0], 0.0);
  EXPECT_EQ(fe[1], 0.0);
}

TEST(Walls, ABoxPushesOnTheFacesTouchedAndTheCornerOnBoth) {
  EnvironmentParams p;
  p.box_min = {-0.3, -0.3, -0.3};
  p.box_max = {0.0, 0.0, 0.0};
  const model::Walls w = walls_of(p, 3);
  EXPECT_EQ(w.count, 6u);
  AxesState s{};
  s[0] = {0.002, 0.0};  // through the x face
  s[1] = {-0.1, 0.0};
  s[2] = {-0.301, 0.0};  // through the lower z face
  std::array<double, 3> fe{};
  model::contact_forces(w, 3, s.data(), fe.data());
  EXPECT_NEAR(fe[0], 2.0, 1e-12);
  EXPECT_EQ(fe[1], 0.0);
  EXPECT_NEAR(fe[2], -1.0, 1e-9) << "the lower face pushes up: f_e along -z";
}

TEST(EnvironmentParams, RefusesGeometryThatDoesNotFitTheAxes) {
  EnvironmentParams both;
  both.wall_normal = {1.0, 0.0};
  both.box_min = {0.0, 0.0};
  both.box_max = {1.0, 1.0};
  EXPECT_THROW(both.validate(2), ParamError);
  EnvironmentParams zero;
  zero.wall_normal = {0.0, 0.0, 0.0};
  EXPECT_THROW(zero.validate(3), ParamError);
  EnvironmentParams short_normal;
  short_normal.wall_normal = {1.0, 0.0};
  try {
    short_normal.validate(3);
    FAIL() << "a 2-entry normal on 3 axes";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "wall.normal");
  }
  EnvironmentParams inverted;
  inverted.box_min = {0.0, 1.0};
  inverted.box_max = {1.0, 0.5};
  EXPECT_THROW(inverted.validate(2), ParamError);
}

TEST(DeviceParams, APerAxisValueIsOneForEveryAxisOrOnePerAxis) {
  DeviceParams p;
  p.mass = {1.0, 1.2, 1.1};
  p.damping = {2.0};
  EXPECT_NO_THROW(p.validate(3));
  EXPECT_EQ(p.axis(1).mass, 1.2);
  EXPECT_EQ(p.axis(2).damping, 2.0);
  try {
    p.validate(2);
    FAIL() << "three masses on two axes";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "mass");
    EXPECT_NE(std::string(e.what()).find("axes: 2"), std::string::npos) << e.what();
  }
  p.mass = {1.0, -1.0, 1.0};
  EXPECT_THROW(p.validate(3), ParamError);
}

TEST(OperatorParams, EveryAxisNeedsItsKnotsAndNoMore) {
  OperatorParams p;
  p.intent[1] = {{0.0, 0.5}};
  try {
    p.validate(3);
    FAIL() << "axis 2 has no knots";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "intent_2");
  }
  p.intent[2] = {{0.0, -0.5}, {1.0, 0.5}};
  const Operator op(p, 3);
  const OperatorSample s = op.step(1.0);
  EXPECT_EQ(s.fh_star[0], 0.0);
  EXPECT_EQ(s.fh_star[1], 0.5);
  EXPECT_EQ(s.fh_star[2], 0.5);
  EXPECT_EQ(s.arm[2].mass, 0.35);
  try {
    p.validate(2);
    FAIL() << "intent_2 on two axes";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "intent_2");
  }
}

using test::moving_plant;

// The paper's profile (period clock, known delay) and the robust one (sample clock, schedule,
// measured delay): the two ways the tool and the round trip are stepped.
class MultiAxisController : public ::testing::TestWithParam<const char*> {};

TEST_P(MultiAxisController, EachAxisCoreIsTheSingleAxisControllerOnThatAxisBitForBit) {
  // Three axes on the one link's round trip: axis i's commands and estimates are what a
  // single-axis controller fed only axis i computes. Sharing the delay model changes nothing.
  const std::size_t n = 3;
  const std::string profile = std::string("controller.profile=") + GetParam();
  Controller multi(test::controller_params(test::paper_deployment(
      {"axes=3", "operator.intent_1=[[0, -0.3]]", "operator.intent_2=[[0, -0.3]]", profile})));
  ASSERT_EQ(multi.axes(), n);
  std::vector<Controller> single;
  single.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    single.emplace_back(test::controller_params(test::paper_deployment({profile})));
  }
  DeviceSample m, s;
  for (long k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    moving_plant(t, n, m, s);
    const ControllerOutput out = multi.step(k, {&m, &s});
    for (std::size_t i = 0; i < n; ++i) {
      const DeviceSample mi = axis_alone(m, i), si = axis_alone(s, i);
      const ControllerOutput one = single[i].step(k, {&mi, &si});
      ASSERT_EQ(bits(out.command.f_cs[i]), bits(one.command.f_cs[0])) << "k " << k << " axis " << i;
      ASSERT_EQ(bits(out.command.f_cm[i]), bits(one.command.f_cm[0])) << "k " << k << " axis " << i;
      ASSERT_TRUE(test::same_bits(multi.axis_telemetry(i).theta, one.telemetry.theta));
      if (i == 0) {
        ASSERT_EQ(bits(out.telemetry.m), bits(one.telemetry.m));
        ASSERT_EQ(bits(out.telemetry.q), bits(one.telemetry.q));
      }
    }
  }
  EXPECT_TRUE(multi.core(2).started());
}

INSTANTIATE_TEST_SUITE_P(Profiles, MultiAxisController, ::testing::Values("paper", "robust"));

TEST(MultiAxisFrame, AContactNormalAlongADeviceAxisChangesNothing) {
  const std::vector<std::string> three = {"axes=3", "operator.intent_1=[[0, -0.3]]",
                                          "operator.intent_2=[[0, -0.3]]"};
  std::vector<std::string> framed = three;
  framed.push_back("controller.contact_normal=[0, 2, 0]");  // y: the frame is y, x, z
  Controller plain(test::controller_params(test::paper_deployment(three)));
  Controller rotated(test::controller_params(test::paper_deployment(framed)));
  DeviceSample m, s;
  for (long k = 0; k < 2000; ++k) {
    moving_plant(static_cast<double>(k) * 1e-3, 3, m, s);
    const ControllerOutput a = plain.step(k, {&m, &s});
    const ControllerOutput b = rotated.step(k, {&m, &s});
    for (std::size_t i = 0; i < 3; ++i) {
      // The same cores on permuted axes: the same forces, to the bit (a frame of unit vectors
      // multiplies by 1 and adds zeros).
      ASSERT_EQ(a.command.f_cs[i], b.command.f_cs[i]) << "k " << k << " axis " << i;
      ASSERT_EQ(a.command.f_cm[i], b.command.f_cm[i]) << "k " << k << " axis " << i;
    }
    ASSERT_TRUE(test::same_bits(plain.axis_telemetry(1).theta, rotated.axis_telemetry(0).theta));
  }
}

TEST(MultiAxisFrame, AContactNormalNeedsTheSameDeviceOnEveryAxis) {
  try {
    test::paper_deployment({"axes=2", "operator.intent_1=[[0, -0.3]]", "master.mass=[1, 1.2]",
                            "slave.mass=[1, 1.2]", "controller.contact_normal=[1, 1]"});
    FAIL() << "a rotated frame over axes of different masses";
  } catch (const runtime::DeploymentError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.contact_normal"), std::string::npos)
        << e.what();
  }
}

TEST(MultiAxisDeployment, AControllerWrittenForOneAxisRefusesMore) {
  try {
    runtime::load_deployment(test::source_path("deployment/controllers/paper-pd-damping.yaml"),
                             {"axes=2", "components.operator.intent_1=[[0, 0]]"});
    FAIL() << "the P+damping controller on two axes";
  } catch (const runtime::DeploymentError& e) {
    EXPECT_NE(std::string(e.what()).find("components.pd_master: handles one axis only "
                                         "(the deployment has axes: 2)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tether
