// The samples components exchange. They are plain structs so the same component code runs
// in the lockstep executor and behind a DDS host; the IDL types mirror them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "framework/port.h"
#include "framework/sample.h"
#include "model/device_dynamics.h"
#include "model/teleop_model.h"

namespace tether {

// Every sample carries all axes of one device (the deployment's `axes:`, 1 to kMaxAxes) in
// fixed arrays: one message, one network path, one round trip for all of them; only the
// first `axes` entries are meaningful.
using model::AxisValues;
using model::kMaxAxes;

// The operator's intent and arm impedance. The hand holds the master, so the arm is
// coupled to it mechanically: the master integrates the coupled dynamics (eq 3) from this
// law instead of a force sampled once a period, which would add a lag the paper does not have.
struct OperatorSample {
  double stamp = 0.0;
  AxisValues fh_star{};       // intentional force f_h* at stamp, per axis [N]
  AxisValues fh_star_rate{};  // its rate, for a first-order hold over the period [N/s]
  std::array<model::Impedance, kMaxAxes> arm{};
};

// The environment's contact law: walls (half-spaces n . x > offset with stiffness and
// damping); the paper's is one wall at x = 0 (free space x < 0).
struct EnvironmentSample {
  double stamp = 0.0;
  model::Walls walls;
};

// One controller command: both device forces, its sequence number and send stamp.
struct CommandSample {
  std::uint64_t seq = 0;
  double sent_at = 0.0;  // controller clock
  AxisValues f_cs{};     // slave command, per axis [N]
  AxisValues f_cm{};     // master command, per axis [N]
  // The round trip the controller measured when it sent this [s] (0: none yet). A device's
  // watch on its controller follows it (framework/safety.h, AgeBound), within a cap.
  double round_trip = 0.0;
};

// A command as delivered: header.arrival is when it reaches the device (its device clock);
// header.safe marks a command sent in the controller's safe mode, which carries no force.
using DeliveredCommand = fw::Arrival<CommandSample>;

// What a device publishes each period.
struct DeviceSample {
  double stamp = 0.0;  // sample time, device clock
  AxisValues x{};      // position, per axis [m]
  AxisValues v{};      // velocity [m/s]
  AxisValues force{};  // measured interaction force: f_h (master) or f_e (slave) [N]
  // Echo of the command in force at `stamp` (docs/design/controller-math.md,
  // "Sub-sample stamps").
  bool has_command = false;
  std::uint64_t command_seq = 0;
  double command_sent_at = 0.0;     // controller clock
  double command_applied_at = 0.0;  // device clock
};

// Axis i of a sample as a one-axis sample (the echo kept): what a single-axis component would
// have been given on that axis. For comparing an N-axis component with single-axis ones.
inline DeviceSample axis_alone(const DeviceSample& s, std::size_t i) {
  DeviceSample one = s;
  one.x = {};
  one.v = {};
  one.force = {};
  one.x[0] = s.x[i];
  one.v[0] = s.v[i];
  one.force[0] = s.force[i];
  return one;
}

}  // namespace tether

// The port types, by the IDL type each travels as, and the key that orders their samples.
TETHER_SAMPLE_TYPE(tether::OperatorSample, "OperatorForce", s.stamp);
TETHER_SAMPLE_TYPE(tether::EnvironmentSample, "EnvironmentForce", s.stamp);
TETHER_SAMPLE_TYPE(tether::CommandSample, "Command", static_cast<double>(s.seq));
TETHER_SAMPLE_TYPE(tether::DeviceSample, "DeviceState", s.stamp);
