#include "environment/environment.h"

#include "common/param_error.h"

namespace tether {

void EnvironmentParams::validate() const {
  require_non_negative(stiffness, "stiffness");
  require_non_negative(damping, "damping");
  require(mass == 0.0, "mass", mass,
          "must be 0: the wall is unilateral, a moving environment mass is not modelled");
}

Environment::Environment(const EnvironmentParams& params) : params_(params) {
  params_.validate();
}

}  // namespace tether
