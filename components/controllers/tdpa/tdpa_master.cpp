// controller/tdpa-master: the master's port of a TDPA channel. It renders the slave's
// coupling force as it arrives, observes the energy its port lets out, and damps whatever
// exceeds the energy that came in at the slave's port; it sends the master's position,
// velocity and inflow energy. It sits beside the master (a direct connection).
#include <algorithm>

#include "common/samples.h"
#include "controllers/port_flow/port_flow.h"
#include "controllers/tdpa/passivity_control.h"
#include "controllers/tdpa/tdpa_params.h"
#include "framework/registry.h"

namespace tether::controllers::tdpa {

class TdpaMaster final : public fw::Component {
 public:
  using Params = TdpaMasterParams;
  TdpaMaster(const TdpaMasterParams& p, fw::Setup& s)
      : p_(p),
        dt_(s.period_s()),
        device_(s.input<DeviceSample>("device", fw::InputPolicy::measurement(),
                                      "the master's state (direct)")),
        flow_in_(s.input<PortFlow>("flow_in", fw::InputPolicy::measurement(),
                                   "the slave's force and inflow")),
        command_(s.output<CommandSample>("command", "f_cm for the master (direct)")),
        flow_out_(s.output<PortFlow>("flow_out", "the master's motion and inflow energy")) {
    s.single_axis_only();  // one axis: its law is written for one
    s.phase(0.5);
    s.signal("f_cm", "N", "force on the master", &f_cm_, fw::SignalFormat::kReal,
             fw::SignalLimit::kCommand);
    s.signal("alpha", "N s/m", "the passivity controller's damper", &alpha_);
    s.signal("energy_in", "J", "energy the master put into the network", &in_);
    s.signal("energy_out", "J", "energy the network let out to the master", &out_);
    s.signal("observed", "J", "slave-port inflow received minus master-port outflow", &obs_);
  }

  void step(const fw::Tick& tick) override {
    const DeviceSample* m = device_.newest();
    const PortFlow* in = flow_in_.newest();
    const double remote_in = in ? in->energy : 0.0;
    double f = 0.0;
    if (m && in && !tick.safe)
      f = std::clamp(-p_.force_scale * in->force, -p_.max_force_n, p_.max_force_n);
    const auto r = po_.step(f, m ? m->v[0] : 0.0, remote_in, dt_, p_.passivity_control);
    f_cm_ = r.force;
    alpha_ = r.damping;
    in_ = po_.energy_in();
    out_ = po_.energy_out();
    obs_ = po_.observed(remote_in);
    write(tick, m);
  }

 private:
  void write(const fw::Tick& tick, const DeviceSample* m) {
    command_.write(command_at(tick, f_cm_, 0.0));
    flow_out_.write(flow_at(tick, m, f_cm_, 0.0, in_));
  }

  TdpaMasterParams p_;
  double dt_;
  fw::In<DeviceSample>& device_;
  fw::In<PortFlow>& flow_in_;
  fw::Out<CommandSample>& command_;
  fw::Out<PortFlow>& flow_out_;
  PortObserver po_;
  double f_cm_ = 0.0, alpha_ = 0.0, in_ = 0.0, out_ = 0.0, obs_ = 0.0;
};

TETHER_COMPONENT(TdpaMaster, "controller/tdpa-master",
                 "TDPA, the master's port: force feedback, passivity observer and controller");

}  // namespace tether::controllers::tdpa
