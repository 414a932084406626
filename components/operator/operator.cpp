#include "operator/operator.h"

#include <algorithm>
#include <cmath>

#include "common/param_error.h"

namespace tether {
namespace {

// A non-empty list (validate() requires it first, naming the axis).
void validate_knots(const std::vector<model::Knot>& intent, const std::string& name,
                    double repeat_s) {
  for (std::size_t i = 0; i < intent.size(); ++i) {
    const std::string key = name + "[" + std::to_string(i) + "]";
    require(std::isfinite(intent[i].t) && std::isfinite(intent[i].value), key, intent[i].t,
            "must be finite");
    if (i > 0) {
      require(intent[i].t > intent[i - 1].t, key, intent[i].t,
              "knot times must increase strictly (previous " + to_text(intent[i - 1].t) + ")");
    }
  }
  if (repeat_s > 0.0) {
    require(intent.front().t == 0.0, name + "[0]", intent.front().t,
            "must be at t = 0 when the intent repeats (repeat_s)");
    require(intent.back().t <= repeat_s, "repeat_s", repeat_s,
            "must be >= the last knot's time (" + to_text(intent.back().t) + " s)");
    require(intent.back().value == intent.front().value, "repeat_s", repeat_s,
            "needs the last knot's force (" + to_text(intent.back().value) +
                " N) equal to the first's (" + to_text(intent.front().value) +
                " N), or each cycle starts with a jump");
  }
}

}  // namespace

void OperatorParams::validate(std::size_t axes) const {
  if (axes == 0) {
    axes = arm_axes.longest();
    for (std::size_t i = 1; i < kMaxAxes; ++i) {
      if (!intent[i].empty()) axes = std::max(axes, i + 1);
    }
  }
  arm_axes.require_axes(axes, "arm");
  arm_axes.require_values(axes, "arm.");
  require_non_negative(repeat_s, "repeat_s");
  for (std::size_t i = 0; i < axes; ++i) {
    require(!intent[i].empty(), intent_key(i), "none",
            "is required: axis " + std::to_string(i) +
                " needs its knots (axes: " + std::to_string(axes) + ")");
    validate_knots(intent[i], intent_key(i), repeat_s);
  }
  for (std::size_t i = axes; i < kMaxAxes; ++i) {
    if (!intent[i].empty()) {
      throw ParamError(intent_key(i), "names an axis the deployment does not have (axes: " +
                                          std::to_string(axes) + ")");
    }
  }
}

Operator::Operator(const OperatorParams& params, std::size_t axes) : params_(params) {
  params_.validate(axes);
  for (std::size_t i = 0; i < axes; ++i) {
    profiles_.emplace_back(params.intent[i]);
    law_.arm[i] = params.arm(i);
  }
}

double Operator::cycle_time(double t) const {
  return params_.repeat_s > 0.0 ? std::fmod(t, params_.repeat_s) : t;
}

OperatorSample Operator::step(double t) const {
  OperatorSample o = law_;
  o.stamp = t;
  const double tc = cycle_time(t);
  for (std::size_t i = 0; i < profiles_.size(); ++i) {
    const model::ValueRate f = profiles_[i].at(tc);
    o.fh_star[i] = f.value;
    o.fh_star_rate[i] = f.rate;
  }
  return o;
}

}  // namespace tether
