// What master and slave components share: the controller's commands (guarded, and dropped at
// the input when the controller cannot have sent them), the optional direct watch on the
// controller, the state they publish, and the values they record of it. Each component
// declares its own law input before these (the order of its table's columns) and its signals.
#pragma once

#include "common/axis_signals.h"
#include "common/device_integrator.h"
#include "common/samples.h"
#include "framework/component.h"
#include "framework/setup.h"

namespace tether {

class DevicePorts {
 public:
  // `integrator`: the device's, whose command checks the input's filter applies.
  DevicePorts(fw::Setup& s, const DeviceIntegrator& integrator, const char* state_doc)
      : command(s.input<CommandSample>("command", fw::InputPolicy::guard(),
                                       "the controller's commands, as the network delivers them")),
        controller_alive(s.input<CommandSample>("controller_alive", fw::InputPolicy::watch(),
                                                "the controller's commands at the source: is it "
                                                "alive (optional; the delayed ones may pause)")
                             .optional()),
        state(s.output<DeviceSample>("state", state_doc)),
        integrator_(integrator) {
    s.phase(0.0);
    command.filter(&command_from_the_past, &integrator.checks());
  }

  // Publishes a step's sample and keeps the values the signals point to.
  void publish(const DeviceSample& s) {
    state.write(s);
    x = s.x;
    v = s.v;
    force = s.force;
    seq = static_cast<double>(s.command_seq);
  }
  // The state a restarted incarnation resumes from: what its predecessor last recorded.
  model::AxesState recorded(const fw::RecordedState& last) const {
    const std::size_t axes = integrator_.axes();
    model::AxesState st{};
    for (std::size_t i = 0; i < axes; ++i) {
      st[i] = {last.at(axis_name("x", i, axes), 0.0), last.at(axis_name("v", i, axes), 0.0)};
    }
    return st;
  }
  // The round trip the controller's newest command says it measured (0 before any): what the
  // watch on the controller follows. The delayed input's, which the plausibility filter has
  // passed; the cap bounds what any command can claim.
  double round_trip_s() const {
    const CommandSample* c = command.newest();
    return c ? c->round_trip : 0.0;
  }
  fw::Counters counters() const {
    return {
        {"commands_rejected_out_of_order", integrator_.rejected_out_of_order()},
        {"commands_refused_implausible", integrator_.refused_implausible() + command.filtered()}};
  }

  fw::In<CommandSample>& command;
  fw::In<CommandSample>& controller_alive;
  fw::Out<DeviceSample>& state;
  AxisValues x{}, v{}, force{};  // the recorded signals
  double seq = 0.0;

 private:
  const DeviceIntegrator& integrator_;
};

}  // namespace tether
