// Signals of a quantity that has a value per axis, named by fw::axis_name.
#pragma once

#include <string>

#include "framework/setup.h"

namespace tether {

using fw::axis_name;

// What a per-axis signal's doc adds: ", axis i" on more axes than one, nothing on one.
inline std::string axis_doc(std::size_t axis, std::size_t axes) {
  return axes == 1 ? "" : ", axis " + std::to_string(axis);
}

inline void axis_signals(fw::Setup& s, const std::string& name, const std::string& unit,
                         const std::string& doc, const double* values,
                         fw::SignalFormat format = fw::SignalFormat::kReal,
                         fw::SignalLimit limit = fw::SignalLimit::kNone) {
  const std::size_t n = s.axes();
  for (std::size_t i = 0; i < n; ++i) {
    s.signal(axis_name(name, i, n), unit, doc + axis_doc(i, n), values + i, format, limit);
  }
}

}  // namespace tether
