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
}

Operator::Operator(const OperatorParams& params) : params_(params), profile_(params.intent) {
  params_.validate();
}

OperatorSample Operator::step(double t) const {
  const model::ValueRate f = profile_.at(t);
  return {t, f.value, f.rate, params_.arm};
}

}  // namespace tether
