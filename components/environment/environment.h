// Environment: walls with stiffness and damping (eq 5; docs/design/controller-math.md,
// "Choices", 1), each a half-space n . x > offset. Without `wall:` or `box:` it is the paper's
// unilateral wall at x = 0 on the first axis. `box:` puts the slave inside a box, one wall per
// face. It publishes its contact law; the slave resolves contact at its integration sub-step,
// which a force sampled once a period could not do for a 1000 N/m wall without adding lag.
#pragma once

#include <vector>

#include "common/samples.h"
#include "framework/params.h"

namespace tether {

struct EnvironmentParams {
  double stiffness = 1000.0;  // k_e [N/m], of every wall
  double damping = 10.0;      // b_e [N s/m]
  double mass = 0.0;          // m_e: a unilateral wall has none; only 0 is accepted
  // One oblique wall: its normal (one entry per axis, pointing into the wall; scaled to unit
  // length) and the offset of its surface along it. Empty normal: not given.
  std::vector<double> wall_normal;
  double wall_offset = 0.0;
  // A box [min, max] per axis, the slave inside. Empty: not given.
  std::vector<double> box_min, box_max;
  void visit(fw::Visit& v);  // environment_component.cpp
  // Throws ParamError; `axes` is the deployment's (0, at read time: the wall's or box's own).
  void validate(std::size_t axes = 0) const;
  model::Walls walls(std::size_t axes) const;
};

class Environment {
 public:
  Environment(const EnvironmentParams& params, std::size_t axes);
  EnvironmentSample step(double t) const { return {t, walls_}; }

 private:
  model::Walls walls_;
};

}  // namespace tether
