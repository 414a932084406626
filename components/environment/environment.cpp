#include "environment/environment.h"

#include <algorithm>
#include <cmath>

#include "common/param_error.h"

namespace tether {

void EnvironmentParams::validate(std::size_t axes) const {
  if (axes == 0) {  // read time: the lists need only agree with one another
    require(box_min.size() == box_max.size(), "box.max", box_max.size(),
            "needs as many entries as box.min (" + std::to_string(box_min.size()) + ")");
    axes = std::max<std::size_t>({1, wall_normal.size(), box_min.size()});
  }
  require_non_negative(stiffness, "stiffness");
  require_non_negative(damping, "damping");
  require(mass == 0.0, "mass", mass,
          "must be 0: the wall is unilateral, a moving environment mass is not modelled");
  const bool wall = !wall_normal.empty(), box = !box_min.empty() || !box_max.empty();
  if (wall && box) throw ParamError("box", "an environment is a wall or a box, not both");
  if (wall) {
    require(wall_normal.size() == axes, "wall.normal", wall_normal.size(),
            "needs one entry per axis (axes: " + std::to_string(axes) + ")");
    double sq = 0.0;
    for (double c : wall_normal) {
      require(std::isfinite(c), "wall.normal", c, "must be finite");
      sq += c * c;
    }
    require(sq > 0.0, "wall.normal", "[0 ...]", "must not be the zero vector");
    require(std::isfinite(wall_offset), "wall.offset", wall_offset, "must be finite");
  }
  if (box) {
    require(box_min.size() == axes, "box.min", box_min.size(),
            "needs one entry per axis (axes: " + std::to_string(axes) + ")");
    require(box_max.size() == axes, "box.max", box_max.size(),
            "needs one entry per axis (axes: " + std::to_string(axes) + ")");
    for (std::size_t i = 0; i < axes; ++i) {
      require(box_min[i] < box_max[i], "box.min", box_min[i],
              "must be < box.max (" + to_text(box_max[i]) + ") on axis " + std::to_string(i));
    }
  }
  require(axes >= 1 && axes <= model::kMaxAxes, "axes", axes, "out of range");
}

model::Walls EnvironmentParams::walls(std::size_t axes) const {
  model::Walls w;
  const auto add = [&](const model::AxisValues& n, double offset) {
    w.wall[w.count++] = {n, offset, stiffness, damping};
  };
  if (!box_min.empty()) {
    for (std::size_t i = 0; i < axes; ++i) {
      model::AxisValues up{}, down{};
      up[i] = 1.0;
      down[i] = -1.0;
      add(up, box_max[i]);     // x_i > max inside the upper face
      add(down, -box_min[i]);  // -x_i > -min: x_i < min
    }
  } else if (!wall_normal.empty()) {
    double sq = 0.0;
    for (double c : wall_normal) sq += c * c;
    const double norm = std::sqrt(sq);
    model::AxisValues n{};
    for (std::size_t i = 0; i < axes; ++i) n[i] = wall_normal[i] / norm;
    add(n, wall_offset);
  } else {
    model::AxisValues n{};
    n[0] = 1.0;  // the paper's wall at x = 0 on the first axis
    add(n, 0.0);
  }
  return w;
}

Environment::Environment(const EnvironmentParams& params, std::size_t axes)
    : walls_((params.validate(axes), params.walls(axes))) {}

}  // namespace tether
