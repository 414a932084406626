// The soak's tracking figure at one tick: |x_m − x_s| on one axis, ‖x_m − x_s‖ over several.
// The verdict (soak_evaluate.cpp) and the live view (live_view.cpp) both report it.
#pragma once

#include <cmath>
#include <cstddef>

namespace tether::soak {

// `diff(i)`: axis i's x_m − x_s.
template <class Diff>
double tracking_norm(std::size_t axes, Diff diff) {
  if (axes == 1) return std::abs(diff(0));
  double sq = 0.0;
  for (std::size_t i = 0; i < axes; ++i) {
    const double e = diff(i);
    sq += e * e;
  }
  return std::sqrt(sq);
}

}  // namespace tether::soak
