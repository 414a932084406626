// device/slave: the slave device in contact with its environment (eqs 4-5), as a component.
#include "common/device_ports.h"
#include "framework/registry.h"
#include "slave/slave.h"

namespace tether {
namespace {

class SlaveComponent final : public fw::Component {
 public:
  using Params = DeviceParams;
  SlaveComponent(const DeviceParams& p, fw::Setup& s)
      : device_(p, s.axes(), 0.0),
        environment_(s.input<EnvironmentSample>("environment", fw::InputPolicy::hold(),
                                                "the contact law of the environment")),
        ports_(s, device_.integrator(),
               "position, velocity, contact force f_e and the echo of the command in force") {
    device_.check_commands(s.period_s());  // what the input's filter applies
    axis_signals(s, "x", "m", "position x_s", ports_.x.data(), fw::SignalFormat::kReal,
                 fw::SignalLimit::kPosition);
    axis_signals(s, "v", "m/s", "velocity", ports_.v.data());
    axis_signals(s, "force", "N", "contact force f_e", ports_.force.data());
    s.signal("command_seq", "", "sequence number of the command in force", &ports_.seq);
  }

  void step(const fw::Tick& tick) override {
    SlaveInputs in;
    in.env = environment_.newest();
    in.commands = ports_.command.arrivals();
    in.n_commands = ports_.command.arrived();
    in.safe = tick.safe;
    const DeviceSample s = device_.step(tick.t, in);
    ports_.publish(s);
  }
  void resume(const fw::RecordedState& last) override {
    device_.resume(ports_.recorded(last), last.t);
  }
  double link_round_trip_s() const override { return ports_.round_trip_s(); }
  fw::Counters counters() const override { return ports_.counters(); }

 private:
  SlaveDevice device_;
  fw::In<EnvironmentSample>& environment_;
  DevicePorts ports_;  // after the law input: the table's columns keep their order
};

}  // namespace

TETHER_COMPONENT(SlaveComponent, "device/slave",
                 "Slave device against its environment: wall contact resolved at the sub-step");

}  // namespace tether
