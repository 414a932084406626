// The part of a device both master and slave share: apply delivered commands at their
// arrival times, never out of order, and integrate the axes with RK4 at a fixed sub-step up
// to the sample time, splitting the sub-step where a command starts acting.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/samples.h"
#include "model/device_dynamics.h"

namespace tether {

struct CommandInForce {
  bool valid = false;  // false: the initial force, before any command arrived
  std::uint64_t seq = 0;
  double sent_at = 0.0;
  double applied_at = 0.0;
  AxisValues force{};  // per axis
};

// What a device accepts as a command of its controller, security on or off: a forged command
// (one DDS packet with a huge sequence number would otherwise lock the real controller out as
// "older") is refused and counted. The controller numbers its commands by its tick k and
// stamps them k Ts, so a genuine command never claims a send time later than the device's own
// clock (plus the clock offset between hosts), and consecutive ones advance by the time
// between their arrivals plus at most the change of the delay.
struct CommandChecks {
  double period_s = 0.0;     // Ts; 0: no checks (a device used outside a graph)
  double max_lead_s = 0.1;   // seq Ts and sent_at at most this far ahead of the arrival
  double max_jump_s = 1.0;   // seq may advance by the arrival gap plus at most this
  double max_force_n = 0.0;  // |force| bound; 0: none
};

// The stateless part of the checks, for the command input's filter (framework/port.h): the
// number and the send stamp claim no time later than the arrival plus the lead, the arrival
// taken as no later than the tick it is delivered to (a forged header may claim any).
inline bool command_from_the_past(const CommandSample& c, const fw::SampleHeader& h, double now,
                                  const void* checks) {
  const auto& k = *static_cast<const CommandChecks*>(checks);
  if (k.period_s <= 0.0) return true;
  const double arrival = std::min(h.arrival, now);
  return static_cast<double>(c.seq) * k.period_s <= arrival + k.max_lead_s &&
         c.sent_at <= arrival + k.max_lead_s;
}

class DeviceIntegrator {
 public:
  // x0 and initial_force: the first `axes` entries, one per axis.
  DeviceIntegrator(std::size_t axes, const AxisValues& x0, const AxisValues& initial_force,
                   double substep_s, double t0)
      : axes_(axes), substep_(substep_s), t_(t0) {
    for (std::size_t i = 0; i < axes; ++i) state_[i].x = x0[i];
    in_force_.force = initial_force;
  }

  // Advances from the last sample time to t. pick(command) selects this device's forces (an
  // AxisValues); accel(t, states, forces, a) fills the axes' accelerations.
  template <class Pick, class Accel>
  void advance(double t, const DeliveredCommand* commands, std::size_t n, const Pick& pick,
               const Accel& accel) {
    for (std::size_t i = 0; i < n; ++i) {
      const DeliveredCommand& c = commands[i];
      // A command sent in the controller's safe mode carries no force and is never applied:
      // the command in force (whose echo the controller measures its round trip on) stays.
      if (c.header.safe) continue;
      if (in_force_.valid && c.sample.seq <= in_force_.seq) {
        ++rejected_;  // older than the one in force: a device never goes back in time
        continue;
      }
      // A command cannot act before the last sample (it arrived after it was taken, as far
      // as the physics already integrated is concerned) nor after t.
      const double at = std::clamp(c.header.arrival, t_, t);
      if (!plausible(c.sample, pick(c.sample), at)) {
        ++implausible_;
        continue;
      }
      integrate_to(at, accel);
      in_force_ = {true, c.sample.seq, c.sample.sent_at, at, pick(c.sample)};
    }
    integrate_to(t, accel);
  }

  // A restarted device: the state an earlier incarnation last recorded, at its time. No
  // command is in force until one arrives (the echo of the old one would be stale).
  void resume(const model::AxesState& s, double t) {
    state_ = s;
    t_ = t;
    in_force_.valid = false;
  }

  void set_checks(const CommandChecks& c) { checks_ = c; }
  const CommandChecks& checks() const { return checks_; }
  std::uint64_t refused_implausible() const { return implausible_; }

  std::size_t axes() const { return axes_; }
  const model::AxesState& state() const { return state_; }
  const CommandInForce& in_force() const { return in_force_; }
  double time() const { return t_; }
  std::uint64_t rejected_out_of_order() const { return rejected_; }

  // The sample's state and echo (positions and velocities of every axis).
  void fill(DeviceSample& s) const {
    fill_state(s);
    fill_echo(s);
  }
  void fill_state(DeviceSample& s) const {
    for (std::size_t i = 0; i < axes_; ++i) {
      s.x[i] = state_[i].x;
      s.v[i] = state_[i].v;
    }
  }
  void fill_echo(DeviceSample& s) const {
    s.has_command = in_force_.valid;
    s.command_seq = in_force_.seq;
    s.command_sent_at = in_force_.sent_at;
    s.command_applied_at = in_force_.applied_at;
  }

 private:
  bool plausible(const CommandSample& c, const AxisValues& force, double at) const {
    if (checks_.period_s <= 0.0) return true;
    for (std::size_t i = 0; i < axes_; ++i) {
      if (!std::isfinite(force[i]) ||
          (checks_.max_force_n > 0.0 && std::abs(force[i]) > checks_.max_force_n))
        return false;
    }
    const double claimed = static_cast<double>(c.seq) * checks_.period_s;
    if (claimed > at + checks_.max_lead_s || c.sent_at > at + checks_.max_lead_s) return false;
    if (!in_force_.valid) return true;
    if (!(c.sent_at > in_force_.sent_at)) return false;  // not newer than the echo it replaces
    const double jump = static_cast<double>(c.seq - in_force_.seq) * checks_.period_s;
    return jump <= (at - in_force_.applied_at) + checks_.max_jump_s;
  }

  template <class Accel>
  void integrate_to(double target, const Accel& accel) {
    const double* f = in_force_.force.data();
    auto a = [&](double tt, const model::AxisState* s, double* out) { accel(tt, s, f, out); };
    while (t_ < target) {
      const double h = std::min(substep_, target - t_);
      // Sub-steps shorter than rounding noise would only accumulate it.
      if (h < 1e-12) {
        t_ = target;
        break;
      }
      if (axes_ == 1) {
        // One axis: the scalar step (the same bits), which the compiler inlines whole; the
        // loops of the N-axis one cost the paper's run about a quarter of its speed.
        state_[0] = model::rk4_step(state_[0], t_, h, [&](double tt, const model::AxisState& s) {
          double acc;
          a(tt, &s, &acc);
          return acc;
        });
      } else {
        model::rk4_step_axes(state_.data(), axes_, t_, h, a);
      }
      t_ += h;
    }
  }

  std::size_t axes_;
  double substep_;
  double t_;
  model::AxesState state_{};
  CommandInForce in_force_;
  CommandChecks checks_;
  std::uint64_t rejected_ = 0;
  std::uint64_t implausible_ = 0;
};

}  // namespace tether
