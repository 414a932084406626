// controller/pd: the textbook baseline of bilateral teleoperation, position forward and force
// back. The slave is driven towards the master's position by a PD law on the delayed states;
// the master renders the slave's measured contact force, scaled. No delay compensation: the
// comparison the adaptive controller is measured against.
//
// The whole component: its parameters (declared once: YAML, defaults, units, checks, docs),
// its ports and signals (declared in the constructor), a step that allocates nothing, and one
// registration line. It lives outside components/ and nothing else names it. It works on any
// number of axes (the deployment's `axes:`): the law runs on each.
#include "common/axis_signals.h"
#include "common/samples.h"
#include "framework/registry.h"

namespace tether::examples {

struct PdParams {
  double kp = 200.0;          // N/m
  double kd = 20.0;           // N s/m
  double force_scale = 1.0;   // master force per newton of contact force
  double max_force_n = 50.0;  // saturation of both commands

  void visit(fw::Visit& v) {
    v.field("kp", kp, "N/m", "stiffness pulling the slave to the master's position").positive();
    v.field("kd", kd, "N s/m", "damping on the velocity difference").non_negative();
    v.field("force_scale", force_scale, "", "force reflected to the master per N of f_e")
        .non_negative();
    v.field("max_force_n", max_force_n, "N", "saturation of both commands").positive();
  }
};

class PdController final : public fw::Component {
 public:
  using Params = PdParams;
  PdController(const PdParams& p, fw::Setup& s)
      : p_(p),
        master_(s.input<DeviceSample>("master", fw::InputPolicy::measurement(),
                                      "the master's state, as the network delivers it")),
        slave_(s.input<DeviceSample>("slave", fw::InputPolicy::measurement(),
                                     "the slave's state, as the network delivers it")),
        command_(s.output<CommandSample>("command", "f_cs and f_cm, numbered")),
        axes_(s.axes()) {
    s.phase(0.5);  // between the devices' samples, as the paper's controller
    // One signal per axis: "f_cs" on one axis, "f_cs.0", "f_cs.1", ... on more.
    axis_signals(s, "f_cs", "N", "command to the slave", f_cs_.data(), fw::SignalFormat::kReal,
                 fw::SignalLimit::kCommand);
    axis_signals(s, "f_cm", "N", "command to the master", f_cm_.data(), fw::SignalFormat::kReal,
                 fw::SignalLimit::kCommand);
    axis_signals(s, "error", "m", "x_m - x_s as the controller sees them", error_.data());
  }

  void step(const fw::Tick& tick) override {
    const DeviceSample* m = master_.newest();
    const DeviceSample* s = slave_.newest();
    f_cs_.fill(0.0);
    f_cm_.fill(0.0);
    error_.fill(0.0);
    for (std::size_t i = 0; m && s && !tick.safe && i < axes_; ++i) {
      error_[i] = m->x[i] - s->x[i];
      f_cs_[i] = clamp(p_.kp * error_[i] + p_.kd * (m->v[i] - s->v[i]));
      f_cm_[i] = clamp(-p_.force_scale * s->force[i]);
    }
    // Numbered by the tick and stamped with its time, as the devices expect of a controller
    // (they refuse a command claiming a later time than it arrived at): a restarted
    // controller goes on where the run is, not from 1.
    CommandSample c;
    c.seq = static_cast<std::uint64_t>(tick.k);
    c.sent_at = tick.t;
    c.f_cs = f_cs_;
    c.f_cm = f_cm_;
    command_.write(c);
  }

 private:
  double clamp(double f) const {
    return f > p_.max_force_n ? p_.max_force_n : (f < -p_.max_force_n ? -p_.max_force_n : f);
  }
  PdParams p_;
  fw::In<DeviceSample>& master_;
  fw::In<DeviceSample>& slave_;
  fw::Out<CommandSample>& command_;
  std::size_t axes_;
  AxisValues f_cs_{}, f_cm_{}, error_{};
};

TETHER_COMPONENT(PdController, "controller/pd",
                 "PD position forward, force back: the undelayed-design baseline");

}  // namespace tether::examples
