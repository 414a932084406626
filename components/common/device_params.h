// Parameters shared by both devices (master and slave have the same shape). The plant's
// values are per axis: one number (the same on every axis) or one per axis.
#pragma once

#include <algorithm>
#include <utility>

#include "common/device_integrator.h"
#include "common/param_error.h"
#include "framework/impedance.h"
#include "framework/params.h"
#include "model/teleop_model.h"

namespace tether {

// The plant: mass [kg], damping [N s/m] and stiffness [N/m] per axis, and axis(i).
struct DeviceParams : fw::AxisImpedance {
  DeviceParams() : fw::AxisImpedance(model::Impedance{1.0, 1.0, 0.0}) {}
  std::vector<double> initial_position{-0.05};  // [m], at rest
  std::vector<double> initial_command{0.0};     // force in force before any command arrives [N]
  double substep_s = 1e-4;                      // RK4 sub-step inside the period
  // Safe mode of the slave: a local PD holding the position where it entered [N/m, N s/m].
  double hold_stiffness = 400.0;
  double hold_damping = 40.0;
  // Which commands are plausibly the controller's (common/device_integrator.h).
  double command_max_lead_s = 0.1;
  double command_max_jump_s = 1.0;
  double command_limit_n = 0.0;  // 0: no bound

  CommandChecks command_checks(double period_s) const {
    return {period_s, command_max_lead_s, command_max_jump_s, command_limit_n};
  }
  AxisValues initial_positions() const { return values(initial_position); }
  AxisValues initial_commands() const { return values(initial_command); }

  void visit(fw::Visit& v) {
    v.field("mass", mass, fw::kPerAxis, "kg", "the device's moving mass").required().positive();
    v.field("damping", damping, fw::kPerAxis, "N s/m", "viscous damping").required().non_negative();
    v.field("stiffness", stiffness, fw::kPerAxis, "N/m", "spring to the origin")
        .required()
        .non_negative();
    v.field("initial_position", initial_position, fw::kPerAxis, "m", "at rest at t = 0").required();
    v.field("initial_command", initial_command, fw::kPerAxis, "N",
            "force in force before the first command arrives (default: the controller's "
            "initial command in the six-section form, else 0)");
    v.field("substep_s", substep_s, "s", "RK4 sub-step inside the period")
        .rule(substep_s > 0.0 && substep_s <= 1e-3, "in (0, 0.001]");
    v.field("hold_stiffness", hold_stiffness, "N/m", "safe mode: PD holding where it entered")
        .non_negative();
    v.field("hold_damping", hold_damping, "N s/m", "safe mode: PD damping").non_negative();
    v.field("command_max_lead_s", command_max_lead_s, "s",
            "refuse a command whose number or send stamp claims a time later than this past the "
            "device's clock (the clock offset between hosts must be smaller)")
        .positive();
    v.field("command_max_jump_s", command_max_jump_s, "s",
            "refuse a command whose number advances more than the time between arrivals plus "
            "this (at least the largest change of the one-way delay)")
        .positive();
    v.field("command_limit_n", command_limit_n, "N", "refuse a command beyond this force (0: none)")
        .non_negative();
  }

  // `axes`: the deployment's; every per-axis list has one value or that many. 0 (read time,
  // before the component knows the deployment): the lists need only agree with one another.
  void validate(std::size_t axes = 0) const {
    const std::pair<const char*, const std::vector<double>*> lists[] = {
        {"mass", &mass},
        {"damping", &damping},
        {"stiffness", &stiffness},
        {"initial_position", &initial_position},
        {"initial_command", &initial_command}};
    if (axes == 0) {
      axes = 1;
      for (const auto& kl : lists) axes = std::max(axes, kl.second->size());
    }
    for (const auto& [key, list] : lists) require_per_axis(*list, axes, key);
    require_values(axes, "");
    require(substep_s > 0.0 && substep_s <= 1e-3, "substep_s", substep_s, "must be in (0, 0.001]");
  }

 private:
  static AxisValues values(const std::vector<double>& v) {
    AxisValues out{};
    for (std::size_t i = 0; i < kMaxAxes; ++i) out[i] = i < v.size() ? v[i] : v[0];
    return out;
  }
};

}  // namespace tether
