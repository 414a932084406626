// A device process that dies and is restarted resumes from the state its last incarnation
// recorded, advanced across the outage as physics had it: never from its initial state, and
// never integrating the whole run from t = 0 (the teleport of the 1-hour soak).
#include <gtest/gtest.h>

#include <cmath>

#include "master/master.h"
#include "slave/slave.h"

namespace tether {
namespace {

constexpr double kTs = 1e-3;

DeviceParams device_params() {
  DeviceParams p;
  p.mass = {1.0};
  p.damping = {1.0};
  p.stiffness = {0.0};
  p.initial_position = {-0.05};
  return p;
}

OperatorSample pushing_operator(double t) {
  OperatorSample op;
  op.stamp = t;
  op.fh_star[0] = 2.0;  // a steady push: the outage's law is then known exactly
  op.fh_star_rate[0] = 0.0;
  op.arm[0] = {0.35, 5.0, 5.0};
  return op;
}

// The paper's wall at x = 0, one axis.
EnvironmentSample wall(double t, double stiffness, double damping) {
  EnvironmentSample e;
  e.stamp = t;
  e.walls.count = 1;
  e.walls.wall[0].normal[0] = 1.0;
  e.walls.wall[0].stiffness = stiffness;
  e.walls.wall[0].damping = damping;
  return e;
}

model::AxesState one_axis(double x, double v) {
  model::AxesState s{};
  s[0] = {x, v};
  return s;
}

// Drives a slave into the wall with a constant command for `until` seconds.
SlaveDevice slave_in_contact(double until, const EnvironmentSample& env, DeviceSample& last) {
  SlaveDevice s(device_params(), 1, 0.0);
  DeliveredCommand push;
  push.sample.seq = 1;
  push.sample.f_cs[0] = 3.0;
  for (long k = 0; k * kTs <= until + 1e-12; ++k) {
    SlaveInputs in;
    in.env = &env;
    in.commands = k == 0 ? &push : nullptr;
    in.n_commands = k == 0 ? 1 : 0;
    last = s.step(static_cast<double>(k) * kTs, in);
  }
  return s;
}

TEST(DeviceResume, ARestartedSlaveHoldsWhereItWasAcrossTheOutageLikeAnUninterruptedHold) {
  const EnvironmentSample env = wall(0.0, 1000.0, 10.0);
  DeviceSample last;
  SlaveDevice uninterrupted = slave_in_contact(2.0, env, last);
  ASSERT_GT(last.x[0], 0.0) << "the scenario must be in contact";
  // The restarted process: the last recorded row is (x, v) at t = 2 s; it joins at 2.5 s.
  SlaveDevice restarted(device_params(), 1, 0.0);
  restarted.resume(one_axis(last.x[0], last.v[0]), last.stamp);
  SlaveInputs in;
  in.env = &env;
  in.safe = true;
  const DeviceSample joined = restarted.step(2.5, in);
  // The same outage without the kill: the slave in its safe mode (hold), tick by tick.
  DeviceSample held;
  for (long k = 2001; k <= 2500; ++k) held = uninterrupted.step(static_cast<double>(k) * kTs, in);
  EXPECT_NEAR(joined.x[0], held.x[0], 1e-12);
  EXPECT_NEAR(joined.v[0], held.v[0], 1e-12);
  EXPECT_NEAR(joined.force[0], held.force[0], 1e-9);
  EXPECT_LT(std::abs(joined.x[0] - last.x[0]), 0.01) << "held near where it was, not teleported";
  EXPECT_FALSE(joined.has_command) << "no command is in force after a restart";
}

TEST(DeviceResume, ARestartedSlaveWaitsForTheWallsLawBeforeIntegratingTheOutage) {
  SlaveDevice restarted(device_params(), 1, 0.0);
  restarted.resume(one_axis(0.004, 0.0), 1.0);
  SlaveInputs none;
  none.safe = true;
  const DeviceSample waiting = restarted.step(1.2, none);
  EXPECT_EQ(waiting.x[0], 0.004);
  EXPECT_TRUE(restarted.resuming());
  const EnvironmentSample env = wall(1.2, 1000.0, 10.0);
  SlaveInputs in;
  in.env = &env;
  in.safe = true;
  const DeviceSample joined = restarted.step(1.201, in);
  EXPECT_FALSE(restarted.resuming());
  EXPECT_GT(joined.force[0], 0.0) << "in contact with the wall it knows of now";
}

TEST(DeviceResume, ARestartedMasterMovesWithTheHandAcrossTheOutageAndRendersNoForce) {
  const OperatorSample op = pushing_operator(0.0);
  MasterDevice uninterrupted(device_params(), 1, 0.0);
  DeviceSample last;
  for (long k = 0; k <= 1000; ++k) {
    MasterInputs in;
    in.op = &op;
    last = uninterrupted.step(static_cast<double>(k) * kTs, in);
  }
  MasterDevice restarted(device_params(), 1, 0.0);
  restarted.resume(one_axis(last.x[0], last.v[0]), last.stamp);
  const OperatorSample now = pushing_operator(1.7);
  MasterInputs in;
  in.op = &now;
  in.safe = true;
  const DeviceSample joined = restarted.step(1.7, in);
  DeviceSample moved;
  for (long k = 1001; k <= 1700; ++k) moved = uninterrupted.step(static_cast<double>(k) * kTs, in);
  EXPECT_NEAR(joined.x[0], moved.x[0], 1e-12);
  EXPECT_NEAR(joined.v[0], moved.v[0], 1e-12);
  EXPECT_NEAR(joined.force[0], moved.force[0], 1e-9);
  EXPECT_GT(joined.x[0], last.x[0]) << "the hand pushed it on";
}

TEST(DeviceResume, ARestartedMasterDoesNotMoveBeforeItHasTheOperatorsLaw) {
  MasterDevice restarted(device_params(), 1, 0.0);
  restarted.resume(one_axis(-0.021, 0.01), 1084.99);
  MasterInputs none;
  none.safe = true;
  const DeviceSample waiting = restarted.step(1087.2, none);
  EXPECT_EQ(waiting.x[0], -0.021);
  EXPECT_TRUE(restarted.resuming());
}

}  // namespace
}  // namespace tether
