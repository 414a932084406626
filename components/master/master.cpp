#include "master/master.h"

#include "model/device_dynamics.h"

namespace tether {

MasterDevice::MasterDevice(const DeviceParams& params, std::size_t axes, double t0)
    : params_((params.validate(axes), params)),
      integ_(axes, params.initial_positions(), params.initial_commands(), params.substep_s, t0) {
  for (std::size_t i = 0; i < axes; ++i) device_[i] = params_.axis(i);
}

void MasterDevice::resume(const model::AxesState& last, double t_last) {
  integ_.resume(last, t_last);
  resume_pending_ = true;
}

void MasterDevice::couple(const OperatorSample* op) {
  if (op) {
    op_ = *op;
    has_op_ = true;
  }
  const std::size_t n = integ_.axes();
  for (std::size_t i = 0; i < n; ++i) {
    dyn_[i] = {device_[i], has_op_ ? op_.arm[i] : model::Impedance{}};
  }
}

DeviceSample MasterDevice::step(double t, const MasterInputs& in) {
  couple(in.op);
  const std::size_t n = integ_.axes();
  const OperatorSample& op = op_;
  if (resume_pending_ && !has_op_) {
    // The hand's law first: without it the outage cannot be integrated. Hold still meanwhile.
    DeviceSample out;
    out.stamp = t;
    integ_.fill_state(out);
    return out;
  }
  const auto pick = [](const CommandSample& c) -> const AxisValues& { return c.f_cm; };
  if (resume_pending_) {
    // The outage: no force rendered; the hand's intent held at what it is now (the operator's
    // law before it is unknown here, and extrapolating its rate back across seconds is worse).
    integ_.advance(t, nullptr, 0, pick,
                   [&](double, const model::AxisState* s, const double*, double* a) {
                     for (std::size_t i = 0; i < n; ++i)
                       a[i] = dyn_[i].acceleration(s[i], 0.0, op.fh_star[i]);
                   });
    resume_pending_ = false;
  }
  const bool hand = has_op_;
  auto fh_star = [&op, hand](std::size_t i, double tt) {
    return hand ? op.fh_star[i] + op.fh_star_rate[i] * (tt - op.stamp) : 0.0;
  };
  const bool safe = in.safe;
  integ_.advance(t, in.commands, safe ? 0 : in.n_commands, pick,
                 [&](double tt, const model::AxisState* s, const double* f, double* a) {
                   for (std::size_t i = 0; i < n; ++i)
                     a[i] = dyn_[i].acceleration(s[i], safe ? 0.0 : f[i], fh_star(i, tt));
                 });
  DeviceSample out;
  out.stamp = t;
  integ_.fill(out);
  for (std::size_t i = 0; i < n; ++i) {
    out.force[i] = dyn_[i].hand_force(integ_.state()[i], safe ? 0.0 : integ_.in_force().force[i],
                                      fh_star(i, t));
  }
  return out;
}

}  // namespace tether
