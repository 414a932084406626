#include "model/matrix_exp.h"

#include <unsupported/Eigen/MatrixFunctions>

namespace tether::model {

Mat7 expm(const Mat7& M) {
  return M.exp();
}
Mat6x6 expm(const Mat6x6& M) {
  return M.exp();
}
Mat2 expm(const Mat2& M) {
  return M.exp();
}

Mat7 piece_transition(const Mat6& A, const Vec6& c, double dt) {
  if (dt == 0.0) return Mat7::Identity();
  Mat7 G = Mat7::Zero();
  G.topLeftCorner<6, 6>() = A * dt;
  G.topRightCorner<6, 1>() = c * dt;
  return expm(G);
}

}  // namespace tether::model
