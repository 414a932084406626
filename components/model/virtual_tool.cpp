#include "model/virtual_tool.h"

#include "model/matrix_exp.h"

namespace tether::model {

VirtualTool::VirtualTool(const Impedance& tool, double alpha_f, double period_s) {
  Mat2 At;
  At << 0, 1, -tool.stiffness / tool.mass, -tool.damping / tool.mass;
  Mat2 Bt;
  Bt << 0, 0, 1.0 / tool.mass, -alpha_f / tool.mass;
  Mat6x6 G = Mat6x6::Zero();
  G.block<2, 2>(0, 0) = At * period_s;
  G.block<2, 2>(0, 2) = Bt * period_s;
  G.block<2, 2>(2, 4) = Mat2::Identity();
  const Mat6x6 E = expm(G);
  phi_ = E.block<2, 2>(0, 0);
  gamma0_ = E.block<2, 2>(0, 2);
  gamma1_ = E.block<2, 2>(0, 4);
}

void VirtualTool::reset(double x, double v, double fh, double fe) {
  state_ << x, v;
  force_prev_ << fh, fe;
}

void VirtualTool::step(double fh, double fe) {
  const Vec2 f(fh, fe);
  state_ = phi_ * state_ + gamma0_ * force_prev_ + gamma1_ * (f - force_prev_);
  force_prev_ = f;
}

}  // namespace tether::model
