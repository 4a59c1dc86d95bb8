// Cyclic Jacobi eigen-decomposition (firmware/mpc/symmetric_eigen.hpp) against Eigen's solver (test only).
#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "firmware/mpc/symmetric_eigen.hpp"

namespace rocket::mpc {
namespace {

using Mat8 = Eigen::Matrix<double, 8, 8>;
using Vec8 = Eigen::Matrix<double, 8, 1>;

TEST(SymmetricEigen, ReconstructsAndMatchesReferenceOnRandomIndefiniteMatrices) {
  std::srand(7);
  for (int trial = 0; trial < 50; ++trial) {
    Mat8 R = Mat8::Random();
    const double scale = std::pow(10.0, (trial % 7) - 3);
    const Mat8 A = scale * (R + R.transpose());
    Vec8 lambda;
    Mat8 V;
    const int sweeps = symmetric_eigen<double, 8>(A, lambda, V);
    EXPECT_LT(sweeps, 16);
    EXPECT_LE((V * lambda.asDiagonal() * V.transpose() - A).norm(), 1e-13 * A.norm());
    EXPECT_LE((V.transpose() * V - Mat8::Identity()).norm(), 1e-13);
    Vec8 mine = lambda;
    std::sort(mine.data(), mine.data() + 8);
    const Vec8 ref = Eigen::SelfAdjointEigenSolver<Mat8>(A).eigenvalues();  // ascending
    EXPECT_LE((mine - ref).cwiseAbs().maxCoeff(), 1e-13 * A.norm());
  }
}

TEST(SymmetricEigen, DiagonalAndZeroMatricesNeedNoSweep) {
  Vec8 lambda;
  Mat8 V;
  EXPECT_EQ((symmetric_eigen<double, 8>(Mat8::Zero(), lambda, V)), 0);
  EXPECT_EQ(lambda, Vec8::Zero());
  Vec8 d;
  d << 3, -1, 2, 0, 5, -7, 1, 4;
  EXPECT_EQ((symmetric_eigen<double, 8>(Mat8(d.asDiagonal()), lambda, V)), 0);
  EXPECT_EQ(lambda, d);
  EXPECT_EQ(V, Mat8::Identity());
}

TEST(SymmetricEigen, FloatIsAccurateToFloatPrecision) {
  std::srand(11);
  Eigen::Matrix<float, 8, 8> R = Eigen::Matrix<float, 8, 8>::Random();
  const Eigen::Matrix<float, 8, 8> A = R + R.transpose();
  Eigen::Matrix<float, 8, 1> lambda;
  Eigen::Matrix<float, 8, 8> V;
  (void)symmetric_eigen<float, 8>(A, lambda, V);
  EXPECT_LE((V * lambda.asDiagonal() * V.transpose() - A).norm(), 1e-5f * A.norm());
}

}  // namespace
}  // namespace rocket::mpc
