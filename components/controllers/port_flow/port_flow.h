// What the two sides of a passivity-based controller send each other across the network:
// the sender's port variables and the energy its port has let into the network so far. Wave
// variables carry the wave in `wave`; the time-domain passivity approach carries position,
// velocity or force. Either way the receiver bounds what it lets out of the network by
// `energy` as it arrives, which is what keeps the channel passive when the delay varies.
#pragma once

#include <cstdint>

#include "common/samples.h"
#include "framework/component.h"
#include "framework/sample.h"

namespace tether::controllers {

struct PortFlow {
  double stamp = 0.0;     // the sender's tick time [s]
  double position = 0.0;  // [m]
  double velocity = 0.0;  // [m/s]
  double force = 0.0;     // [N]
  double wave = 0.0;      // a wave variable [sqrt(W)]
  double energy = 0.0;    // the energy the sender has put into the channel since the start [J]
};

// What one side sends the other this tick: its device's motion (nothing before the device's
// first sample), the force at its port, its wave and its cumulative energy.
inline PortFlow flow_at(const fw::Tick& tick, const DeviceSample* device, double force, double wave,
                        double energy) {
  return {tick.t, device ? device->x[0] : 0.0, device ? device->v[0] : 0.0, force, wave, energy};
}

// The command a side gives its own device, numbered by the tick and stamped with its time as
// the devices expect of a controller; each device reads only its own field.
inline CommandSample command_at(const fw::Tick& tick, double f_cm, double f_cs) {
  CommandSample c;
  c.seq = static_cast<std::uint64_t>(tick.k);
  c.sent_at = tick.t;
  c.f_cm[0] = f_cm;  // one axis: these controllers refuse more (fw::Setup::single_axis_only)
  c.f_cs[0] = f_cs;
  return c;
}

}  // namespace tether::controllers

TETHER_SAMPLE_TYPE(tether::controllers::PortFlow, "PortFlow", s.stamp);
