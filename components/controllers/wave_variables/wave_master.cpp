// controller/wave-master: the master's end of a wave-variable channel. It sits beside the
// master (a direct connection, no network between them), turns the master's velocity and the
// arriving wave v into the force the master feels and the wave u it sends. The network is
// only between the two ends, so nothing here depends on the delay.
#include "common/samples.h"
#include "controllers/port_flow/port_flow.h"
#include "controllers/wave_variables/wave_math.h"
#include "controllers/wave_variables/wave_params.h"
#include "framework/registry.h"

namespace tether::controllers::wave {

class WaveMaster final : public fw::Component {
 public:
  using Params = WaveMasterParams;
  WaveMaster(const WaveMasterParams& p, fw::Setup& s)
      : p_(p),
        dt_(s.period_s()),
        device_(s.input<DeviceSample>("device", fw::InputPolicy::measurement(),
                                      "the master's state (direct)")),
        wave_in_(s.input<PortFlow>("wave_in", fw::InputPolicy::measurement(),
                                   "the wave v from the slave's side")),
        command_(s.output<CommandSample>("command", "f_cm for the master (direct)")),
        wave_out_(s.output<PortFlow>("wave_out", "the wave u to the slave's side")) {
    s.single_axis_only();  // one axis: its law is written for one
    s.phase(0.5);
    s.signal("f_cm", "N", "force on the master, -F", &f_cm_, fw::SignalFormat::kReal,
             fw::SignalLimit::kCommand);
    s.signal("u", "sqrt(W)", "wave sent", &u_);
    s.signal("v", "sqrt(W)", "wave used (after the reservoir)", &v_);
    s.signal("energy_sent", "J", "sum of u^2/2 dt sent", &sent_);
    s.signal("reservoir", "J", "energy received and not yet let out", &reservoir_);
    s.signal("port_energy", "J", "energy into the channel at this port, sum (u^2 - v^2)/2 dt",
             &port_energy_);
  }

  void step(const fw::Tick& tick) override {
    const DeviceSample* m = device_.newest();
    const PortFlow* in = wave_in_.newest();
    v_ = 0.0;
    if (in) v_ = p_.energy_limit ? reservoir_of_.pass(in->wave, in->energy, dt_) : in->wave;
    reservoir_ = reservoir_of_.available();
    MasterPort port;
    if (m && !tick.safe) port = master_port(p_.impedance, m->v[0], v_);
    f_cm_ = -port.force;
    u_ = port.wave_out;
    sent_ += 0.5 * u_ * u_ * dt_;
    port_energy_ += 0.5 * (u_ * u_ - v_ * v_) * dt_;
    write(tick, m);
  }

 private:
  void write(const fw::Tick& tick, const DeviceSample* m) {
    command_.write(command_at(tick, f_cm_, 0.0));
    wave_out_.write(flow_at(tick, m, -f_cm_, u_, sent_));
  }

  WaveMasterParams p_;
  double dt_;
  fw::In<DeviceSample>& device_;
  fw::In<PortFlow>& wave_in_;
  fw::Out<CommandSample>& command_;
  fw::Out<PortFlow>& wave_out_;
  EnergyReservoir reservoir_of_;
  double f_cm_ = 0.0, u_ = 0.0, v_ = 0.0, sent_ = 0.0, reservoir_ = 0.0, port_energy_ = 0.0;
};

TETHER_COMPONENT(WaveMaster, "controller/wave-master",
                 "wave variables, the master's end (Niemeyer & Slotine; energy reservoir)");

}  // namespace tether::controllers::wave
