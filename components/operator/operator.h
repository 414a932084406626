// Operator model: the arm's passive impedance (eq 2) and the intentional force f_h*(t),
// a raised-cosine profile through knots taken from the deployment
// (docs/design/controller-math.md, "The reference scenario"), on every axis: `intent` on the
// first, `intent_1` ... on the others; the arm's values per axis.
#pragma once

#include <array>
#include <vector>

#include "common/samples.h"
#include "framework/impedance.h"
#include "framework/params.h"
#include "model/raised_cosine.h"

namespace tether {

struct OperatorParams {
  fw::AxisImpedance arm_axes{model::Impedance{0.35, 5.0, 5.0}};  // the arm, per axis
  // f_h* knots [s, N] of each axis, strictly increasing in t: intent[0] is the key `intent`,
  // intent[i] the key `intent_i`.
  std::array<std::vector<model::Knot>, kMaxAxes> intent{{{{0.0, 0.0}}}};
  // > 0: the intent repeats with this period (free-motion and contact cycles for a long soak).
  // The first knot must be at t = 0 and the last at or before repeat_s with the same force, so
  // a cycle joins the next without a jump.
  double repeat_s = 0.0;
  model::Impedance arm(std::size_t i = 0) const { return arm_axes.axis(i); }
  void visit(fw::Visit& v);  // operator_component.cpp
  // Throws ParamError; `axes` is the deployment's (each needs its knots). 0 (read time): the
  // axes the knots and lists given name.
  void validate(std::size_t axes = 0) const;
  static std::string intent_key(std::size_t axis) {
    return axis == 0 ? "intent" : "intent_" + std::to_string(axis);
  }
};

class Operator {
 public:
  Operator(const OperatorParams& params, std::size_t axes);
  OperatorSample step(double t) const;
  double intent_at(double t, std::size_t axis = 0) const {
    return profiles_[axis].at(cycle_time(t)).value;
  }
  double cycle_time(double t) const;

 private:
  OperatorParams params_;
  std::vector<model::RaisedCosineProfile> profiles_;  // one per axis
  OperatorSample law_;                                // the arm's impedance, filled once
};

}  // namespace tether
