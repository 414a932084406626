// Physical dynamics of the two sides, integrated with RK4 (docs/design/controller-math.md,
// "The reference scenario"):
//  - master + operator arm, rigidly coupled by the hand (eqs 1-3);
//  - slave against a unilateral wall at x = 0, free space x < 0 (eqs 4-5; "Choices", 1).
// The force on the partner (f_h, f_e) is an output computed from the same state.
#pragma once

#include <algorithm>

#include "model/teleop_model.h"

namespace tether::model {

struct AxisState {
  double x = 0.0;
  double v = 0.0;
};

// Master held by the operator: (m_m+m_h) a = f_cm + f_h* - (b_m+b_h) v - (k_m+k_h) x.
struct MasterArmDynamics {
  Impedance master;
  Impedance arm;
  // Inline: RK4 calls it four times a sub-step, and inlined, the sums of the two bodies'
  // coefficients are computed once a step rather than once a call (the same sums).
  double acceleration(const AxisState& s, double f_cm, double fh_star) const {
    const double M1 = master.mass + arm.mass;
    const double D1 = master.damping + arm.damping;
    const double K1 = master.stiffness + arm.stiffness;
    return (f_cm + fh_star - D1 * s.v - K1 * s.x) / M1;
  }
  // f_h from the arm's law (2): f_h = f_h* - (m_h a + b_h v + k_h x).
  double hand_force(const AxisState& s, double f_cm, double fh_star) const;
};

// Slave against a wall whose surface is the origin: f_e = max(0, k_e x + b_e v) for x > 0.
struct SlaveWallDynamics {
  Impedance slave;
  double wall_stiffness = 0.0;
  double wall_damping = 0.0;
  double contact_force(const AxisState& s) const {
    if (s.x <= 0.0) return 0.0;
    return std::max(0.0, wall_stiffness * s.x + wall_damping * s.v);
  }
  double acceleration(const AxisState& s, double f_cs) const {
    return (f_cs - contact_force(s) - slave.damping * s.v - slave.stiffness * s.x) / slave.mass;
  }
};

// One classical RK4 step of x' = v, v' = accel(t, x, v).
template <class Accel>
AxisState rk4_step(const AxisState& s, double t, double h, const Accel& accel) {
  const double k1x = s.v;
  const double k1v = accel(t, s);
  const AxisState s2{s.x + 0.5 * h * k1x, s.v + 0.5 * h * k1v};
  const double k2x = s2.v;
  const double k2v = accel(t + 0.5 * h, s2);
  const AxisState s3{s.x + 0.5 * h * k2x, s.v + 0.5 * h * k2v};
  const double k3x = s3.v;
  const double k3v = accel(t + 0.5 * h, s3);
  const AxisState s4{s.x + h * k3x, s.v + h * k3v};
  const double k4x = s4.v;
  const double k4v = accel(t + h, s4);
  return {s.x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x),
          s.v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)};
}

}  // namespace tether::model
