// Signals of a quantity that has a value per axis: `name` on one axis (the columns the
// single-axis deployments have always had), `name.0`, `name.1`, ... on more.
#pragma once

#include <string>

#include "framework/setup.h"

namespace tether {

inline std::string axis_name(const std::string& name, std::size_t axis, std::size_t axes) {
  return axes == 1 ? name : name + "." + std::to_string(axis);
}

inline void axis_signals(fw::Setup& s, const std::string& name, const std::string& unit,
                         const std::string& doc, const double* values,
                         fw::SignalFormat format = fw::SignalFormat::kReal,
                         fw::SignalLimit limit = fw::SignalLimit::kNone) {
  const std::size_t n = s.axes();
  for (std::size_t i = 0; i < n; ++i) {
    s.signal(axis_name(name, i, n), unit, n == 1 ? doc : doc + ", axis " + std::to_string(i),
             values + i, format, limit);
  }
}

}  // namespace tether
