// Physical dynamics of the two sides, integrated with RK4 (docs/design/controller-math.md,
// "The reference scenario"), on 1 to kMaxAxes axes:
//  - master + operator arm, rigidly coupled by the hand (eqs 1-3), axis by axis;
//  - slave against walls, each a half-space n . x > offset (eqs 4-5; "Choices", 1). The
//    paper's wall is normal [1] at offset 0 on one axis; an oblique normal couples the axes.
// The force on the partner (f_h, f_e) is an output computed from the same state.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "model/teleop_model.h"

namespace tether::model {

// The most axes a device has: a 6-DOF haptic pair. Samples hold this many, fixed, so that
// they and everything that steps them stay allocation-free.
inline constexpr std::size_t kMaxAxes = 6;
// Whether `n` is an axis count a device may have: a whole number in [1, kMaxAxes] (not NaN).
constexpr bool is_axis_count(double n) {
  return n >= 1.0 && n <= static_cast<double>(kMaxAxes) &&
         n == static_cast<double>(static_cast<long>(n));
}
// The most walls an environment has: the faces of a box in kMaxAxes axes.
inline constexpr std::size_t kMaxWalls = 2 * kMaxAxes;

using AxisValues = std::array<double, kMaxAxes>;

struct AxisState {
  double x = 0.0;
  double v = 0.0;
};

using AxesState = std::array<AxisState, kMaxAxes>;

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

// A wall: the half-space n . x > offset is inside it. In contact it pushes back along -n with
// f_n = max(0, k_e p + b_e p'), p = n . x - offset the penetration (n of unit length).
struct Wall {
  AxisValues normal{};
  double offset = 0.0;
  double stiffness = 0.0;
  double damping = 0.0;
};

// The walls an environment is made of (a box is 2N of them).
struct Walls {
  std::array<Wall, kMaxWalls> wall{};
  std::size_t count = 0;
};

// Sum of the walls' contact forces on the slave, per axis: f_e, the force the slave exerts on
// the environment (positive along +n into a wall). With one axis, normal 1 and offset 0 this is
// the paper's f_e = max(0, k_e x + b_e v) for x > 0, with the same arithmetic.
inline void contact_forces(const Walls& walls, std::size_t axes, const AxisState* s, double* fe) {
  for (std::size_t i = 0; i < axes; ++i) fe[i] = 0.0;
  for (std::size_t w = 0; w < walls.count; ++w) {
    const Wall& wall = walls.wall[w];
    double p = wall.normal[0] * s[0].x;
    double pv = wall.normal[0] * s[0].v;
    for (std::size_t i = 1; i < axes; ++i) {
      p += wall.normal[i] * s[i].x;
      pv += wall.normal[i] * s[i].v;
    }
    p -= wall.offset;
    if (p <= 0.0) continue;
    const double fn = std::max(0.0, wall.stiffness * p + wall.damping * pv);
    for (std::size_t i = 0; i < axes; ++i) fe[i] += wall.normal[i] * fn;
  }
}

// Slave against its walls: m_s a = f_cs - f_e - b_s v - k_s x, axis by axis.
struct SlaveWallDynamics {
  const Impedance* slave = nullptr;  // per axis
  const Walls* walls = nullptr;
  std::size_t axes = 1;
  // a[i] from the state of every axis (contact couples them) and the force on each.
  void acceleration(const AxisState* s, const double* f_cs, double* a) const {
    if (axes == 1) {
      a[0] = acceleration1(s[0], f_cs[0]);
      return;
    }
    AxisValues fe;
    contact_forces(*walls, axes, s, fe.data());
    for (std::size_t i = 0; i < axes; ++i) {
      const Impedance& z = slave[i];
      a[i] = (f_cs[i] - fe[i] - z.damping * s[i].v - z.stiffness * s[i].x) / z.mass;
    }
  }
  // One axis: a constant axis count, so that the inlined contact law loses its loops over
  // axes, which RK4's forty calls a period made a quarter of the slave's cost.
  double acceleration1(const AxisState& s, double f_cs) const {
    double fe = 0.0;
    contact_forces(*walls, 1, &s, &fe);
    const Impedance& z = slave[0];
    return (f_cs - fe - z.damping * s.v - z.stiffness * s.x) / z.mass;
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

// The same step on n axes at once: accel(t, states, a) fills the n accelerations from every
// axis' state (a wall's normal couples them). Axis by axis, the arithmetic of rk4_step.
template <class Accel>
void rk4_step_axes(AxisState* s, std::size_t n, double t, double h, const Accel& accel) {
  AxesState s2{}, s3{}, s4{};
  AxisValues k1v{}, k2v{}, k3v{}, k4v{};  // zeroed: accel fills only the first n
  accel(t, s, k1v.data());
  for (std::size_t i = 0; i < n; ++i)
    s2[i] = {s[i].x + 0.5 * h * s[i].v, s[i].v + 0.5 * h * k1v[i]};
  accel(t + 0.5 * h, s2.data(), k2v.data());
  for (std::size_t i = 0; i < n; ++i)
    s3[i] = {s[i].x + 0.5 * h * s2[i].v, s[i].v + 0.5 * h * k2v[i]};
  accel(t + 0.5 * h, s3.data(), k3v.data());
  for (std::size_t i = 0; i < n; ++i) s4[i] = {s[i].x + h * s3[i].v, s[i].v + h * k3v[i]};
  accel(t + h, s4.data(), k4v.data());
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = {s[i].x + h / 6.0 * (s[i].v + 2 * s2[i].v + 2 * s3[i].v + s4[i].v),
            s[i].v + h / 6.0 * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] + k4v[i])};
  }
}

}  // namespace tether::model
