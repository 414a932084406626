#include "model/device_dynamics.h"

#include <algorithm>

namespace tether::model {

double MasterArmDynamics::acceleration(const AxisState& s, double f_cm, double fh_star) const {
  const double M1 = master.mass + arm.mass;
  const double D1 = master.damping + arm.damping;
  const double K1 = master.stiffness + arm.stiffness;
  return (f_cm + fh_star - D1 * s.v - K1 * s.x) / M1;
}

double MasterArmDynamics::hand_force(const AxisState& s, double f_cm, double fh_star) const {
  const double a = acceleration(s, f_cm, fh_star);
  return fh_star - (arm.mass * a + arm.damping * s.v + arm.stiffness * s.x);
}

double SlaveWallDynamics::contact_force(const AxisState& s) const {
  if (s.x <= 0.0) return 0.0;
  return std::max(0.0, wall_stiffness * s.x + wall_damping * s.v);
}

double SlaveWallDynamics::acceleration(const AxisState& s, double f_cs) const {
  return (f_cs - contact_force(s) - slave.damping * s.v - slave.stiffness * s.x) / slave.mass;
}

}  // namespace tether::model
