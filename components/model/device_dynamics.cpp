#include "model/device_dynamics.h"

namespace tether::model {

double MasterArmDynamics::hand_force(const AxisState& s, double f_cm, double fh_star) const {
  const double a = acceleration(s, f_cm, fh_star);
  return fh_star - (arm.mass * a + arm.damping * s.v + arm.stiffness * s.x);
}

}  // namespace tether::model
