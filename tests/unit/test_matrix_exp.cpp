#include <gtest/gtest.h>

#include <cmath>

#include "model/matrix_exp.h"

namespace tether::model {
namespace {

TEST(MatrixExp, RotationGeneratorGivesRotation) {
  Mat2 G;
  G << 0, -0.7, 0.7, 0;
  const Mat2 R = expm(G);
  EXPECT_NEAR(R(0, 0), std::cos(0.7), 1e-15);
  EXPECT_NEAR(R(1, 0), std::sin(0.7), 1e-15);
}

TEST(MatrixExp, SevenBySevenMatchesEigenDecompositionOfASimilarDiagonal) {
  // M = S D S^-1 with a known S: exp(M) = S exp(D) S^-1.
  Mat7 S = Mat7::Identity();
  for (int i = 0; i < 6; ++i) S(i, i + 1) = 0.3 * (i + 1);
  Mat7 Sinv = Mat7::Identity();  // inverse of a unit upper bidiagonal, by back substitution
  for (int c = 0; c < 7; ++c) {
    for (int r = c - 1; r >= 0; --r) Sinv(r, c) = -S(r, r + 1) * Sinv(r + 1, c);
  }
  ASSERT_LE((S * Sinv - Mat7::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  Mat7 D = Mat7::Zero();
  Mat7 expD = Mat7::Zero();
  for (int i = 0; i < 7; ++i) {
    D(i, i) = -0.5 * i + 0.2;
    expD(i, i) = std::exp(D(i, i));
  }
  const Mat7 got = expm(Mat7(S * D * Sinv));
  const Mat7 want = S * expD * Sinv;
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MatrixExp, PieceTransitionIsTheForcedResponseOfAScalarLag) {
  // x' = a x + c over dt: x(dt) = e^{a dt} x0 + c (e^{a dt} - 1)/a.
  Mat6 A = Mat6::Zero();
  A(0, 0) = -50.0;
  Vec6 c = Vec6::Zero();
  c(0) = 2.0;
  const double dt = 1e-3;
  const Mat7 F = piece_transition(A, c, dt);
  EXPECT_NEAR(F(0, 0), std::exp(-0.05), 1e-15);
  EXPECT_NEAR(F(0, 6), 2.0 * std::expm1(-0.05) / -50.0, 1e-15);
  EXPECT_EQ(F(6, 6), 1.0);
  EXPECT_EQ(piece_transition(A, c, 0.0), Mat7::Identity());
}

}  // namespace
}  // namespace tether::model
