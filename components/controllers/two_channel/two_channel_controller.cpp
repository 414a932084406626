#include "two_channel_controller.h"

namespace tether::controllers {

namespace {
DeviceView view(const DeviceSample& d) {
  return {d.x[0], d.v[0], d.force[0]};  // one axis (single_axis_only)
}
}  // namespace

TwoChannelController::TwoChannelController(const TwoChannelGains& gains, TwoChannelLaw law,
                                           fw::Setup& s)
    : gains_(gains),
      law_(law),
      master_(s.input<DeviceSample>("master", fw::InputPolicy::measurement(),
                                    "the master's state, as the network delivers it")),
      slave_(s.input<DeviceSample>("slave", fw::InputPolicy::measurement(),
                                   "the slave's state, as the network delivers it")),
      command_(s.output<CommandSample>("command", "f_cs and f_cm, numbered by the tick")) {
  s.single_axis_only();
  s.phase(0.5);  // between the devices' samples, as the paper's controller
  s.signal("f_cs", "N", "command to the slave", &out_.f_cs, fw::SignalFormat::kReal,
           fw::SignalLimit::kCommand);
  s.signal("f_cm", "N", "command to the master", &out_.f_cm, fw::SignalFormat::kReal,
           fw::SignalLimit::kCommand);
  s.signal("error", "m", "x_m - x_s as the controller sees them", &out_.error);
}

void TwoChannelController::step(const fw::Tick& tick) {
  const DeviceSample* m = master_.newest();
  const DeviceSample* s = slave_.newest();
  // Safe mode, or nothing received yet from one side: command nothing rather than act on a
  // state that is stale or missing.
  out_ = (m && s && !tick.safe) ? law_(gains_, view(*m), view(*s)) : TwoChannelForces{};
  // Numbered by the tick and stamped with its time, as the devices expect of a controller:
  // a restarted controller goes on where the run is, not from 1.
  CommandSample c;
  c.seq = static_cast<std::uint64_t>(tick.k);
  c.sent_at = tick.t;
  c.f_cs[0] = out_.f_cs;
  c.f_cm[0] = out_.f_cm;
  command_.write(c);
}

}  // namespace tether::controllers
