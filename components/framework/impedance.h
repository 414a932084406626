// A mass-damper-spring as a parameter group {mass, damping, stiffness}: the shape the
// devices, the operator's arm and the controller's tool share.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "framework/params.h"
#include "model/teleop_model.h"

namespace tether::fw {

inline Checks& impedance(Visit& v, const std::string& key, model::Impedance& z,
                         const std::string& doc) {
  return v.raw().group({key, "", doc}, [&z](ParamVisitor& inner) {
    Visit vi(inner);
    vi.field("mass", z.mass, "kg", "mass").required().positive();
    vi.field("damping", z.damping, "N s/m", "viscous damping").required().non_negative();
    vi.field("stiffness", z.stiffness, "N/m", "stiffness").required().non_negative();
  });
}

// The same group with a value per axis: each of mass, damping and stiffness one number (every
// axis) or one per axis.
struct AxisImpedance {
  std::vector<double> mass, damping, stiffness;
  AxisImpedance() = default;
  explicit AxisImpedance(const model::Impedance& z)
      : mass{z.mass}, damping{z.damping}, stiffness{z.stiffness} {}
  model::Impedance axis(std::size_t i) const {
    return {per_axis(mass, i), per_axis(damping, i), per_axis(stiffness, i)};
  }
  // The axes its lists give (their longest), and a ParamError naming `key.mass` (...) unless
  // each has one value or `axes`.
  std::size_t longest() const { return std::max({mass.size(), damping.size(), stiffness.size()}); }
  void require_axes(std::size_t axes, const std::string& key) const {
    require_per_axis(mass, axes, key + ".mass");
    require_per_axis(damping, axes, key + ".damping");
    require_per_axis(stiffness, axes, key + ".stiffness");
  }
  // A ParamError naming `prefix` + "mass" (...) unless every axis' values are in range.
  void require_values(std::size_t axes, const std::string& prefix) const {
    for (std::size_t i = 0; i < axes; ++i) {
      const model::Impedance z = axis(i);
      require_positive(z.mass, prefix + "mass");
      require_non_negative(z.damping, prefix + "damping");
      require_non_negative(z.stiffness, prefix + "stiffness");
    }
  }
};

inline Checks& axis_impedance(Visit& v, const std::string& key, AxisImpedance& z,
                              const std::string& doc) {
  return v.raw().group({key, "", doc}, [&z](ParamVisitor& inner) {
    Visit vi(inner);
    vi.field("mass", z.mass, kPerAxis, "kg", "mass").required().positive();
    vi.field("damping", z.damping, kPerAxis, "N s/m", "viscous damping").required().non_negative();
    vi.field("stiffness", z.stiffness, kPerAxis, "N/m", "stiffness").required().non_negative();
  });
}

}  // namespace tether::fw
