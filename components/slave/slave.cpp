#include "slave/slave.h"

#include "model/device_dynamics.h"

namespace tether {

SlaveDevice::SlaveDevice(const DeviceParams& params, double t0)
    : params_(params),
      integ_(params.initial_position, params.initial_command, params.substep_s, t0) {
  params_.validate();
}

DeviceSample SlaveDevice::step(double t, const SlaveInputs& in) {
  if (in.env) env_ = *in.env;
  const model::SlaveWallDynamics dyn{params_.device, env_.stiffness, env_.damping};
  integ_.advance(
      t, in.commands, in.n_commands, [](const CommandSample& c) { return c.f_cs; },
      [&](double, const model::AxisState& s, double f) { return dyn.acceleration(s, f); });
  DeviceSample out;
  out.stamp = t;
  out.x = integ_.state().x;
  out.v = integ_.state().v;
  out.force = dyn.contact_force(integ_.state());
  integ_.fill_echo(out);
  return out;
}

}  // namespace tether
