#include "model/raised_cosine.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tether::model {

RaisedCosineProfile::RaisedCosineProfile(std::vector<Knot> knots) : knots_(std::move(knots)) {}

ValueRate RaisedCosineProfile::at(double t) const noexcept {
  if (knots_.empty()) return {};
  if (t <= knots_.front().t) return {knots_.front().value, 0.0};
  if (t >= knots_.back().t) return {knots_.back().value, 0.0};
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                                   [](double x, const Knot& k) { return x < k.t; });
  const Knot& b = *it;
  const Knot& a = *(it - 1);
  const double span = b.t - a.t;
  const double s = (t - a.t) / span;
  const double df = b.value - a.value;
  return {a.value + df * 0.5 * (1.0 - std::cos(M_PI * s)),
          df * 0.5 * M_PI * std::sin(M_PI * s) / span};
}

}  // namespace tether::model
