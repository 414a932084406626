// Test support: controller inputs from a plausible moving plant that the controller's model
// does not match exactly, so that θ̂ moves when it may. Each axis follows a sinusoid, axis i's
// scaled by 1 + i/2 so that the axes differ, and echoes the command sent kEchoLag earlier.
#pragma once

#include <cmath>
#include <cstddef>

#include "common/samples.h"

namespace tether::test {

constexpr double kEchoLag = 0.06;  // [s] the echoed command was sent this long before t

inline void moving_plant(double t, std::size_t axes, DeviceSample& master, DeviceSample& slave) {
  master.has_command = slave.has_command = true;
  master.stamp = slave.stamp = t - kEchoLag / 2;
  for (std::size_t i = 0; i < axes; ++i) {
    const double a = 1.0 + 0.5 * static_cast<double>(i);
    master.x[i] = -0.05 + 0.01 * a * std::sin(a * t);
    slave.x[i] = master.x[i] + 1e-4 * std::cos(3 * t);
    master.v[i] = slave.v[i] = 0.01 * a * a * std::cos(a * t);
    master.force[i] = 0.2 * std::sin(2 * a * t);
  }
  master.command_sent_at = slave.command_sent_at = t - kEchoLag;
  master.command_applied_at = slave.command_applied_at = t - kEchoLag / 2;
}

}  // namespace tether::test
