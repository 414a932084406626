// operator/intent: the operator model (eq 2) with its intent f_h*(t), as a component.
#include "common/axis_signals.h"
#include "framework/registry.h"
#include "operator/operator.h"

namespace tether {
namespace {

class OperatorComponent final : public fw::Component {
 public:
  using Params = OperatorParams;
  OperatorComponent(const OperatorParams& p, fw::Setup& s)
      : op_(p, s.axes()),
        force_(s.output<OperatorSample>(
            "force", "the intent f_h* with its rate, and the arm's impedance (the hand's law)")) {
    // After the devices: what it writes at tick k acts over the master's next period (the
    // one-sample coupling rule), so before tick 0 it writes its law at t = 0.
    s.phase(0.75);
    axis_signals(s, "fh_star", "N", "the intent f_h*(t)", fh_star_.data());
  }
  void initial_outputs() override { write(0.0); }
  void step(const fw::Tick& tick) override { write(tick.t); }

 private:
  void write(double t) {
    const OperatorSample o = op_.step(t);
    force_.write(o);
    fh_star_ = o.fh_star;
  }
  Operator op_;
  fw::Out<OperatorSample>& force_;
  AxisValues fh_star_{};
};

}  // namespace

void OperatorParams::visit(fw::Visit& v) {
  fw::axis_impedance(v, "arm", arm_axes, "the arm's passive impedance (eq 2), per axis").required();
  for (std::size_t i = 0; i < kMaxAxes; ++i) {
    std::vector<std::array<double, 2>> knots;
    for (const model::Knot& k : intent[i]) knots.push_back({k.t, k.value});
    fw::Checks& c = v.field(OperatorParams::intent_key(i), knots, "t, force",
                            i == 0 ? "knots [t, f_h*] (s, N), raised cosine between"
                                   : "the same on axis " + std::to_string(i) +
                                         " (needed when the deployment has that axis)");
    if (i == 0) c.required();
    intent[i] = fw::to_knots(knots);
  }
  v.field("repeat_s", repeat_s, "s", "> 0: the intent repeats with this period").non_negative();
}

TETHER_COMPONENT(OperatorComponent, "operator/intent",
                 "Operator model: the arm's impedance and a raised-cosine intent through knots");

}  // namespace tether
