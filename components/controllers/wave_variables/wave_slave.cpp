// controller/wave-slave: the slave's end of a wave-variable channel. The arriving wave u
// becomes a velocity command that a local PD makes the slave follow; the PD's force goes back
// as the wave v. It sits beside the slave (a direct connection).
#include "common/samples.h"
#include "controllers/port_flow/port_flow.h"
#include "controllers/wave_variables/wave_math.h"
#include "controllers/wave_variables/wave_params.h"
#include "framework/registry.h"

namespace tether::controllers::wave {

class WaveSlave final : public fw::Component {
 public:
  using Params = WaveSlaveParams;
  WaveSlave(const WaveSlaveParams& p, fw::Setup& s)
      : p_(p),
        dt_(s.period_s()),
        device_(s.input<DeviceSample>("device", fw::InputPolicy::measurement(),
                                      "the slave's state (direct)")),
        wave_in_(s.input<PortFlow>("wave_in", fw::InputPolicy::measurement(),
                                   "the wave u from the master's side")),
        command_(s.output<CommandSample>("command", "f_cs for the slave (direct)")),
        wave_out_(s.output<PortFlow>("wave_out", "the wave v to the master's side")) {
    s.single_axis_only();  // one axis: its law is written for one
    s.phase(0.5);
    s.signal("f_cs", "N", "force on the slave, the local PD's F", &f_cs_, fw::SignalFormat::kReal,
             fw::SignalLimit::kCommand);
    s.signal("x_d", "m", "the integrated velocity command", &x_d_, fw::SignalFormat::kReal,
             fw::SignalLimit::kPosition);
    s.signal("u", "sqrt(W)", "wave used (after the reservoir)", &u_);
    s.signal("v", "sqrt(W)", "wave sent", &v_);
    s.signal("energy_sent", "J", "sum of v^2/2 dt sent", &sent_);
    s.signal("reservoir", "J", "energy received and not yet let out", &reservoir_);
    s.signal("port_energy", "J", "energy into the channel at this port, sum (v^2 - u^2)/2 dt",
             &port_energy_);
  }

  void step(const fw::Tick& tick) override {
    const DeviceSample* s = device_.newest();
    const PortFlow* in = wave_in_.newest();
    u_ = 0.0;
    if (in) u_ = p_.energy_limit ? reservoir_of_.pass(in->wave, in->energy, dt_) : in->wave;
    reservoir_ = reservoir_of_.available();
    SlavePort port;
    if (s && !started_) x_d_ = s->x[0];  // the command starts where the slave is
    started_ = started_ || s != nullptr;
    if (s && !tick.safe) {
      port = slave_port(p_.impedance, p_.kp, p_.kd, u_, x_d_, s->x[0], s->v[0]);
      x_d_ += port.xdot_d * dt_;
    }
    f_cs_ = port.force;
    v_ = port.wave_out;
    sent_ += 0.5 * v_ * v_ * dt_;
    port_energy_ += 0.5 * (v_ * v_ - u_ * u_) * dt_;
    write(tick, s);
  }

 private:
  void write(const fw::Tick& tick, const DeviceSample* s) {
    command_.write(command_at(tick, 0.0, f_cs_));
    wave_out_.write(flow_at(tick, s, f_cs_, v_, sent_));
  }

  WaveSlaveParams p_;
  double dt_;
  fw::In<DeviceSample>& device_;
  fw::In<PortFlow>& wave_in_;
  fw::Out<CommandSample>& command_;
  fw::Out<PortFlow>& wave_out_;
  EnergyReservoir reservoir_of_;
  bool started_ = false;
  double f_cs_ = 0.0, x_d_ = 0.0, u_ = 0.0, v_ = 0.0, sent_ = 0.0, reservoir_ = 0.0,
         port_energy_ = 0.0;
};

TETHER_COMPONENT(WaveSlave, "controller/wave-slave",
                 "wave variables, the slave's end: velocity command, local PD, force back");

}  // namespace tether::controllers::wave
