// Signals: the values a component records every tick and publishes for the monitor, each
// declared once with its unit and meaning. Tables, recording.csv, the monitor's streams,
// recording.meta.json and the soak's checks are derived from these declarations.
#pragma once

#include <string>

namespace tether::fw {

// The name of a per-axis signal or column: `name` on one axis (what single-axis deployments
// have always had), `name.0`, `name.1`, ... on more.
inline std::string axis_name(const std::string& name, std::size_t axis, std::size_t axes) {
  return axes == 1 ? name : name + "." + std::to_string(axis);
}

enum class SignalFormat {
  kReal,  // written with 10 significant digits
  kFlag,  // 0 or 1, written as an integer
  // The shortest text that reads back as the same double: for values a test replays bit for
  // bit (a controller's recorded inputs, and then its outputs). Up to 24 characters.
  kExact,
};

// Divergence: a signal with a limit class is checked against the deployment's bounds every
// tick (divergence.max_position_m, divergence.max_command_n), and must stay finite.
enum class SignalLimit { kNone, kPosition, kCommand };

struct SignalInfo {
  std::string name;
  std::string unit;
  std::string doc;
  const double* value = nullptr;  // read by the host after each step
  SignalFormat format = SignalFormat::kReal;
  SignalLimit limit = SignalLimit::kNone;
};

}  // namespace tether::fw
