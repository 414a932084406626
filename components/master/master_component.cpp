// device/master: the master device held by the operator (eqs 1-3), as a component.
#include "common/device_ports.h"
#include "framework/registry.h"
#include "master/master.h"

namespace tether {
namespace {

class MasterComponent final : public fw::Component {
 public:
  using Params = DeviceParams;
  MasterComponent(const DeviceParams& p, fw::Setup& s)
      : device_(p, s.axes(), 0.0),
        operator_(s.input<OperatorSample>("operator", fw::InputPolicy::hold(),
                                          "the hand's law: intent f_h* and arm impedance")),
        ports_(s, device_.integrator(),
               "position, velocity, hand force f_h and the echo of the command in force") {
    device_.check_commands(s.period_s());  // what the input's filter applies
    axis_signals(s, "x", "m", "position x_m", ports_.x.data(), fw::SignalFormat::kReal,
                 fw::SignalLimit::kPosition);
    axis_signals(s, "v", "m/s", "velocity", ports_.v.data());
    axis_signals(s, "force", "N", "hand force f_h", ports_.force.data());
    axis_signals(s, "fh_star", "N",
                 "the intent f_h* of the hand's law in force (its sample's value)",
                 fh_star_.data());
    s.signal("command_seq", "", "sequence number of the command in force", &ports_.seq);
  }

  void step(const fw::Tick& tick) override {
    MasterInputs in;
    in.op = operator_.newest();
    in.commands = ports_.command.arrivals();
    in.n_commands = ports_.command.arrived();
    in.safe = tick.safe;
    const DeviceSample s = device_.step(tick.t, in);
    ports_.publish(s);
    if (in.op) {
      fh_star_ = in.op->fh_star;
    } else {
      fh_star_.fill(0.0);
    }
  }
  void resume(const fw::RecordedState& last) override {
    device_.resume(ports_.recorded(last), last.t);
  }
  double link_round_trip_s() const override { return ports_.round_trip_s(); }
  fw::Counters counters() const override { return ports_.counters(); }

 private:
  MasterDevice device_;
  fw::In<OperatorSample>& operator_;
  DevicePorts ports_;  // after the law input: the table's columns keep their order
  AxisValues fh_star_{};
};

}  // namespace

TETHER_COMPONENT(MasterComponent, "device/master",
                 "Master device held by the operator: the coupled master-arm dynamics (RK4)");

}  // namespace tether
