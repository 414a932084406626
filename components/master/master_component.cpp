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
      : device_(p, 0.0),
        operator_(s.input<OperatorSample>("operator", fw::InputPolicy::hold(),
                                          "the hand's law: intent f_h* and arm impedance")),
        ports_(s, device_.integrator(),
               "position, velocity, hand force f_h and the echo of the command in force") {
    device_.check_commands(s.period_s());  // what the input's filter applies
    s.signal("x", "m", "position x_m", &ports_.x, fw::SignalFormat::kReal,
             fw::SignalLimit::kPosition);
    s.signal("v", "m/s", "velocity", &ports_.v);
    s.signal("force", "N", "hand force f_h", &ports_.force);
    s.signal("fh_star", "N", "the intent f_h* of the hand's law in force (its sample's value)",
             &fh_star_);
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
    fh_star_ = in.op ? in.op->fh_star : 0.0;
  }
  void resume(const fw::RecordedState& last) override {
    device_.resume({last.at("x", 0.0), last.at("v", 0.0)}, last.t);
  }
  double link_round_trip_s() const override { return ports_.round_trip_s(); }
  fw::Counters counters() const override { return ports_.counters(); }

 private:
  MasterDevice device_;
  fw::In<OperatorSample>& operator_;
  DevicePorts ports_;  // after the law input: the table's columns keep their order
  double fh_star_ = 0.0;
};

}  // namespace

TETHER_COMPONENT(MasterComponent, "device/master",
                 "Master device held by the operator: the coupled master-arm dynamics (RK4)");

}  // namespace tether
