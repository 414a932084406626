// controller/tdpa-slave: the slave's port of a TDPA channel. A PD couples the slave to the
// master's position as it arrives; the passivity observer and controller at this port keep
// the energy let out to the slave within what the master's port put in. It sends its force
// (the master renders it) and its inflow energy. It sits beside the slave (direct).
#include <algorithm>

#include "common/samples.h"
#include "controllers/port_flow/port_flow.h"
#include "controllers/tdpa/passivity_control.h"
#include "controllers/tdpa/tdpa_params.h"
#include "framework/registry.h"

namespace tether::controllers::tdpa {

class TdpaSlave final : public fw::Component {
 public:
  using Params = TdpaSlaveParams;
  TdpaSlave(const TdpaSlaveParams& p, fw::Setup& s)
      : p_(p),
        dt_(s.period_s()),
        device_(s.input<DeviceSample>("device", fw::InputPolicy::measurement(),
                                      "the slave's state (direct)")),
        flow_in_(s.input<PortFlow>("flow_in", fw::InputPolicy::measurement(),
                                   "the master's motion and inflow")),
        command_(s.output<CommandSample>("command", "f_cs for the slave (direct)")),
        flow_out_(s.output<PortFlow>("flow_out", "the slave's force and inflow energy")) {
    s.single_axis_only();  // one axis: its law is written for one
    s.phase(0.5);
    s.signal("f_cs", "N", "force on the slave", &f_cs_, fw::SignalFormat::kReal,
             fw::SignalLimit::kCommand);
    s.signal("alpha", "N s/m", "the passivity controller's damper", &alpha_);
    s.signal("energy_in", "J", "energy the slave put into the network", &in_);
    s.signal("energy_out", "J", "energy the network let out to the slave", &out_);
    s.signal("observed", "J", "master-port inflow received minus slave-port outflow", &obs_);
  }

  void step(const fw::Tick& tick) override {
    const DeviceSample* s = device_.newest();
    const PortFlow* in = flow_in_.newest();
    const double remote_in = in ? in->energy : 0.0;
    double f = 0.0;
    if (s && in && !tick.safe) {
      f = std::clamp(p_.kp * (in->position - s->x[0]) + p_.kd * (in->velocity - s->v[0]),
                     -p_.max_force_n, p_.max_force_n);
    }
    const auto r = po_.step(f, s ? s->v[0] : 0.0, remote_in, dt_, p_.passivity_control);
    f_cs_ = r.force;
    alpha_ = r.damping;
    in_ = po_.energy_in();
    out_ = po_.energy_out();
    obs_ = po_.observed(remote_in);
    write(tick, s);
  }

 private:
  void write(const fw::Tick& tick, const DeviceSample* s) {
    command_.write(command_at(tick, 0.0, f_cs_));
    flow_out_.write(flow_at(tick, s, f_cs_, 0.0, in_));
  }

  TdpaSlaveParams p_;
  double dt_;
  fw::In<DeviceSample>& device_;
  fw::In<PortFlow>& flow_in_;
  fw::Out<CommandSample>& command_;
  fw::Out<PortFlow>& flow_out_;
  PortObserver po_;
  double f_cs_ = 0.0, alpha_ = 0.0, in_ = 0.0, out_ = 0.0, obs_ = 0.0;
};

TETHER_COMPONENT(TdpaSlave, "controller/tdpa-slave",
                 "TDPA, the slave's port: PD coupling, passivity observer and controller");

}  // namespace tether::controllers::tdpa
