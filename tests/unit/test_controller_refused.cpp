// While the devices refuse commands (safe mode), the controller must not identify: the
// plant then answers to a hold the command history does not contain, and fitting θ̂ to it
// is what drove soaks into divergence after a run of short safe episodes. Identification
// resumes only once the devices echo a command sent after the last refused tick.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/controller.h"
#include "support/moving_plant.h"
#include "support/paper.h"

namespace tether {
namespace {

constexpr double kTs = 1e-3;
using test::kEchoLag;

// One axis of test::moving_plant, which the model does not match exactly.
struct Plant {
  DeviceSample master, slave;
  void at(double t) { test::moving_plant(t, 1, master, slave); }
};

class ControllerRefused : public ::testing::Test {
 protected:
  ControllerRefused() : d_(test::paper_deployment()), controller_(test::controller_params(d_)) {}
  ControllerOutput step(long k, bool refused) {
    plant_.at(static_cast<double>(k) * kTs);
    return controller_.step(k, {&plant_.master, &plant_.slave, refused});
  }
  runtime::Deployment d_;
  Controller controller_;
  Plant plant_;
};

TEST_F(ControllerRefused, ThetaHoldsUntilTheEchoPassesTheLastRefusedTick) {
  ControllerOutput out;
  for (long k = 0; k < 1500; ++k) out = step(k, false);
  ASSERT_TRUE(out.telemetry.identifying);
  const model::Theta before = out.telemetry.theta;
  for (long k = 1500; k < 1600; ++k) out = step(k, false);
  ASSERT_GT((out.telemetry.theta - before).norm(), 0.0) << "the plant must move θ̂ at all";

  // Refused for 100 ticks: θ̂ stands still.
  const model::Theta held = out.telemetry.theta;
  for (long k = 1600; k < 1700; ++k) {
    out = step(k, true);
    ASSERT_FALSE(out.telemetry.identifying) << "k = " << k;
    ASSERT_EQ(out.telemetry.theta, held) << "k = " << k;
    ASSERT_TRUE(std::isfinite(out.command.f_cm[0]) && std::isfinite(out.command.f_cs[0]));
  }
  // Accepted again, but the echo still shows commands sent before tick 1699: still held.
  long resumed = -1;
  for (long k = 1700; k < 1900 && resumed < 0; ++k) {
    out = step(k, false);
    if (out.telemetry.identifying) {
      resumed = k;
    } else {
      ASSERT_EQ(out.telemetry.theta, held) << "k = " << k;
    }
  }
  // The echo lags 60 ticks: the first command sent after 1699 comes back at 1760.
  EXPECT_EQ(resumed, 1699 + std::lround(kEchoLag / kTs) + 1);
  for (long k = resumed + 1; k < resumed + 100; ++k) out = step(k, false);
  EXPECT_GT((out.telemetry.theta - held).norm(), 0.0) << "identification resumed";
}

// A device that restarted has no command in force until one reaches it: for those ticks the
// controller cannot step its core (the 1-minute soak's controller aborted on the skipped
// ticks when the echoes came back). It holds its last command and restarts the core after.
TEST_F(ControllerRefused, ADeviceWithoutACommandInForcePausesTheCoreWhichThenRestarts) {
  ControllerOutput out;
  for (long k = 0; k < 1000; ++k) out = step(k, false);
  ASSERT_TRUE(out.telemetry.active);
  const model::Theta learnt = out.telemetry.theta;
  const double f_cs = out.command.f_cs[0];
  for (long k = 1000; k < 1050; ++k) {
    plant_.at(static_cast<double>(k) * kTs);
    plant_.slave.has_command = false;  // the restarted slave
    out = controller_.step(k, {&plant_.master, &plant_.slave, true});
    EXPECT_EQ(out.command.f_cs[0], f_cs) << "the last command, held";
  }
  for (long k = 1050; k < 1200; ++k) out = step(k, false);  // would abort on a skipped tick
  EXPECT_TRUE(out.telemetry.active);
  EXPECT_TRUE(std::isfinite(out.command.f_cs[0]));
  EXPECT_GT(controller_.core().last().k, 1100);
  EXPECT_EQ(learnt.size(), out.telemetry.theta.size());
}

TEST_F(ControllerRefused, ARestartAfterSafeModeIdentifiesOnlyFromItsOwnCommands) {
  ControllerOutput out;
  for (long k = 0; k < 1000; ++k) out = step(k, false);
  ASSERT_TRUE(out.telemetry.identifying);
  // The host froze the controller through a long episode from tick 1000 and restarts it at
  // tick 1500.
  controller_.suspend(1000 * kTs);
  out = step(1500, false);
  const model::Theta kept = out.telemetry.theta;
  EXPECT_FALSE(out.telemetry.identifying);
  long resumed = -1;
  for (long k = 1501; k < 1700 && resumed < 0; ++k) {
    out = step(k, false);
    if (out.telemetry.identifying) {
      resumed = k;
    } else {
      ASSERT_EQ(out.telemetry.theta, kept) << "k = " << k;
    }
  }
  EXPECT_EQ(resumed, 1500 + std::lround(kEchoLag / kTs));
}

// After an outage the delayed samples still in flight, and a killed device's last one, show
// the devices as they were before it: the core restarts only from samples taken after the
// outage began, and holds its last command until then (the 1-hour soak's controller
// restarted on the dead master's last sample and pulled toward where it had been).
TEST_F(ControllerRefused, ARestartAfterSafeModeWaitsForSamplesTakenAfterTheOutageBegan) {
  ControllerOutput out;
  for (long k = 0; k < 1000; ++k) out = step(k, false);
  ASSERT_TRUE(out.telemetry.active);
  ASSERT_NE(out.command.f_cs[0], 0.0);
  const long before = controller_.core().last().k;
  const CommandSample last = out.command;
  plant_.at(0.99);
  const DeviceSample dead_master = plant_.master;  // stamped 0.96 s, before the outage
  controller_.suspend(1.0);
  for (long k = 1500; k < 1600; ++k) {
    plant_.at(static_cast<double>(k) * kTs);
    out = controller_.step(k, {&dead_master, &plant_.slave, false});
    ASSERT_EQ(out.command.f_cs[0], last.f_cs[0]) << "k = " << k;
    ASSERT_EQ(out.command.f_cm[0], last.f_cm[0]) << "k = " << k;
  }
  EXPECT_EQ(controller_.core().last().k, before) << "the core waited";
  out = step(1600, false);  // the new master's first sample
  EXPECT_EQ(controller_.core().last().k, 1600);
  EXPECT_TRUE(out.telemetry.active);
  EXPECT_FALSE(out.telemetry.identifying) << "nothing it sent has come back yet";
}

// A restarted controller process continues with what its predecessor learnt: θ̂ from the last
// recorded row (projected into its bounds), not θ̂_init. It starts from measurements taken
// after that row, and identifies only once the devices echo one of its own commands.
TEST_F(ControllerRefused, AResumedControllerStartsFromTheRecordedEstimates) {
  const model::ControllerGains& g = test::controller_params(d_).gains;
  model::Theta recorded = 0.5 * (g.theta_min + g.theta_max);
  recorded(6) = g.theta_max(6) + 1.0;  // out of bounds: projected
  const double t_last = 1.0;
  controller_.resume(recorded, t_last);
  ControllerOutput out;
  long first_active = -1;
  long identifying_from = -1;
  for (long k = 1000; k < 1300; ++k) {
    out = step(k, false);
    if (first_active < 0 && out.telemetry.active) {
      first_active = k;
      model::Theta expected = recorded;
      expected(6) = g.theta_max(6);
      EXPECT_EQ(out.telemetry.theta, expected) << "k = " << k;
    }
    if (identifying_from < 0 && out.telemetry.identifying) identifying_from = k;
  }
  ASSERT_GE(first_active, 0);
  // The plant's samples are stamped t - 30 ms: the first after t_last = 1 s comes at 1031.
  EXPECT_EQ(first_active, 1000 + std::lround(kEchoLag / 2 / kTs) + 1);
  // Identification waits for the echo of a command this incarnation sent (60 ms later).
  EXPECT_EQ(identifying_from, first_active - 1 + std::lround(kEchoLag / kTs) + 1);
}

}  // namespace
}  // namespace tether
