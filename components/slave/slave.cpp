#include "slave/slave.h"

#include <algorithm>

#include "model/device_dynamics.h"

namespace tether {

SlaveDevice::SlaveDevice(const DeviceParams& params, std::size_t axes, double t0)
    : params_((params.validate(axes), params)),
      integ_(axes, params.initial_positions(), params.initial_commands(), params.substep_s, t0) {
  for (std::size_t i = 0; i < axes; ++i) device_[i] = params_.axis(i);
}

void SlaveDevice::resume(const model::AxesState& last, double t_last) {
  integ_.resume(last, t_last);
  resume_pending_ = true;
}

DeviceSample SlaveDevice::step(double t, const SlaveInputs& in) {
  if (in.env) {
    // The walls it has, not the whole array: a copy a tick of kMaxWalls walls cost the paper's
    // run a few percent.
    env_.stamp = in.env->stamp;
    env_.walls.count = in.env->walls.count;
    std::copy_n(in.env->walls.wall.begin(), in.env->walls.count, env_.walls.wall.begin());
    has_env_ = true;
  }
  const std::size_t n = integ_.axes();
  const model::SlaveWallDynamics dyn{device_.data(), &env_.walls, n};
  const double kx = params_.hold_stiffness, kv = params_.hold_damping;
  const auto pick = [](const CommandSample& c) -> const AxisValues& { return c.f_cs; };
  // The safe mode's local PD, holding every axis where it was entered.
  const auto hold = [&](const model::AxisState* s, double* f) {
    for (std::size_t i = 0; i < n; ++i) f[i] = -kx * (s[i].x - hold_x_[i]) - kv * s[i].v;
  };
  if (resume_pending_) {
    if (!has_env_) return sample(t);  // the wall's law first: the slave may be touching it
    // The outage: holding where the last incarnation left it, as its safe mode does.
    for (std::size_t i = 0; i < n; ++i) hold_x_[i] = integ_.state()[i].x;
    integ_.advance(t, nullptr, 0, pick,
                   [&](double, const model::AxisState* s, const double*, double* a) {
                     AxisValues f;
                     hold(s, f.data());
                     dyn.acceleration(s, f.data(), a);
                   });
    holding_ = true;
    resume_pending_ = false;
  }
  if (in.safe && !holding_) {
    for (std::size_t i = 0; i < n; ++i) hold_x_[i] = integ_.state()[i].x;
  }
  holding_ = in.safe;
  const bool holding = holding_;
  integ_.advance(t, in.commands, holding ? 0 : in.n_commands, pick,
                 [&](double, const model::AxisState* s, const double* f, double* a) {
                   if (!holding) return dyn.acceleration(s, f, a);
                   AxisValues h;
                   hold(s, h.data());
                   dyn.acceleration(s, h.data(), a);
                 });
  return sample(t);
}

DeviceSample SlaveDevice::sample(double t) const {
  DeviceSample out;
  out.stamp = t;
  integ_.fill(out);
  model::contact_forces(env_.walls, integ_.axes(), integ_.state().data(), out.force.data());
  return out;
}

}  // namespace tether
