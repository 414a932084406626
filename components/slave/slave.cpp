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
  if (in.safe && !holding_) hold_x_ = integ_.state().x;
  holding_ = in.safe;
  const bool hold = holding_;
  const double kx = params_.hold_stiffness, kv = params_.hold_damping, x0 = hold_x_;
  integ_.advance(
      t, in.commands, hold ? 0 : in.n_commands, [](const CommandSample& c) { return c.f_cs; },
      [&](double, const model::AxisState& s, double f) {
        return dyn.acceleration(s, hold ? -kx * (s.x - x0) - kv * s.v : f);
      });
  DeviceSample out;
  out.stamp = t;
  out.x = integ_.state().x;
  out.v = integ_.state().v;
  out.force = dyn.contact_force(integ_.state());
  integ_.fill_echo(out);
  return out;
}

}  // namespace tether
