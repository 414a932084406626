#include "master/master.h"

#include "model/device_dynamics.h"

namespace tether {

MasterDevice::MasterDevice(const DeviceParams& params, double t0)
    : params_(params),
      integ_(params.initial_position, params.initial_command, params.substep_s, t0) {
  params_.validate();
}

DeviceSample MasterDevice::step(double t, const MasterInputs& in) {
  if (in.op) {
    op_ = *in.op;
    has_op_ = true;
  }
  const model::MasterArmDynamics dyn{params_.device, has_op_ ? op_.arm : model::Impedance{}};
  const OperatorSample& op = op_;
  const bool hand = has_op_;
  auto fh_star = [&op, hand](double tt) {
    return hand ? op.fh_star + op.fh_star_rate * (tt - op.stamp) : 0.0;
  };
  const bool safe = in.safe;
  integ_.advance(
      t, in.commands, safe ? 0 : in.n_commands, [](const CommandSample& c) { return c.f_cm; },
      [&](double tt, const model::AxisState& s, double f) {
        return dyn.acceleration(s, safe ? 0.0 : f, fh_star(tt));
      });
  DeviceSample out;
  out.stamp = t;
  out.x = integ_.state().x;
  out.v = integ_.state().v;
  out.force = dyn.hand_force(integ_.state(), safe ? 0.0 : integ_.in_force().force, fh_star(t));
  integ_.fill_echo(out);
  return out;
}

}  // namespace tether
