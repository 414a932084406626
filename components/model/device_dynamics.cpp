#include "model/device_dynamics.h"

#include <cmath>

namespace tether::model {

double MasterArmDynamics::hand_force(const AxisState& s, double f_cm, double fh_star) const {
  const double a = acceleration(s, f_cm, fh_star);
  return fh_star - (arm.mass * a + arm.damping * s.v + arm.stiffness * s.x);
}

double normal_force(const Walls& walls, std::size_t axes, const AxisState* s) {
  AxisValues fe;
  contact_forces(walls, axes, s, fe.data());
  double sq = 0.0;
  for (std::size_t i = 0; i < axes; ++i) sq += fe[i] * fe[i];
  return std::sqrt(sq);
}

}  // namespace tether::model
