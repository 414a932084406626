#include "operator/operator.h"

#include <cmath>

#include "common/param_error.h"

namespace tether {

void OperatorParams::validate() const {
  require(arm.mass > 0.0, "arm.mass", arm.mass, "must be > 0");
  require_non_negative(arm.damping, "arm.damping");
  require_non_negative(arm.stiffness, "arm.stiffness");
  require(!intent.empty(), "intent", intent.size(), "needs at least one knot");
  for (std::size_t i = 0; i < intent.size(); ++i) {
    const std::string key = "intent[" + std::to_string(i) + "]";
    require(std::isfinite(intent[i].t) && std::isfinite(intent[i].value), key, intent[i].t,
            "must be finite");
    if (i > 0) {
      require(intent[i].t > intent[i - 1].t, key, intent[i].t,
              "knot times must increase strictly (previous " + to_text(intent[i - 1].t) + ")");
    }
  }
  require_non_negative(repeat_s, "repeat_s");
  if (repeat_s > 0.0) {
    require(intent.front().t == 0.0, "intent[0]", intent.front().t,
            "must be at t = 0 when the intent repeats (repeat_s)");
    require(intent.back().t <= repeat_s, "repeat_s", repeat_s,
            "must be >= the last knot's time (" + to_text(intent.back().t) + " s)");
    require(intent.back().value == intent.front().value, "repeat_s", repeat_s,
            "needs the last knot's force (" + to_text(intent.back().value) +
                " N) equal to the first's (" + to_text(intent.front().value) +
                " N), or each cycle starts with a jump");
  }
}

Operator::Operator(const OperatorParams& params) : params_(params), profile_(params.intent) {
  params_.validate();
}

double Operator::cycle_time(double t) const {
  return params_.repeat_s > 0.0 ? std::fmod(t, params_.repeat_s) : t;
}

OperatorSample Operator::step(double t) const {
  const model::ValueRate f = profile_.at(cycle_time(t));
  return {t, f.value, f.rate, params_.arm};
}

}  // namespace tether
