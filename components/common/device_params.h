// Parameters shared by both devices (master and slave have the same shape).
#pragma once

#include "common/param_error.h"
#include "model/teleop_model.h"

namespace tether {

struct DeviceParams {
  model::Impedance device{1.0, 1.0, 0.0};
  double initial_position = -0.05;  // [m], at rest
  double initial_command = 0.0;     // force in force before any command arrives [N]
  double substep_s = 1e-4;          // RK4 sub-step inside the period
  // Safe mode of the slave: a local PD holding the position where it entered [N/m, N s/m].
  double hold_stiffness = 400.0;
  double hold_damping = 40.0;

  void validate() const {
    require_positive(device.mass, "mass");
    require_non_negative(device.damping, "damping");
    require_non_negative(device.stiffness, "stiffness");
    require(substep_s > 0.0 && substep_s <= 1e-3, "substep_s", substep_s, "must be in (0, 0.001]");
  }
};

}  // namespace tether
