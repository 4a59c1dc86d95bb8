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
    // Cyclic Jacobi is backward stable: a rotation changes two rows and two columns, rounding each entry it
    // touches by ~eps of its size, and an entry is touched 2 (n - 1) times a sweep: the backward error (and
    // V's loss of orthogonality) is <= ~2 sweeps (n - 1) eps |A|, 5e-14 |A| at the 16-sweep cap (2e-14 at the
    // 5-6 sweeps double takes; a numpy replica of this routine: <= 28 eps = 6e-15); the eigenvalues move by no
    // more (Weyl), Eigen's by less. 1e-13 is 2 x the cap's bound.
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
  // The same bound in float, whose stopping test (eps_f |A|) ends after 4-5 sweeps (the replica above):
  // 2 x 5 x 7 x eps_f (1.19e-7) = 8.3e-6 |A| (the replica: <= 19 eps_f = 2.2e-6); 1e-5 holds it.
  EXPECT_LE((V * lambda.asDiagonal() * V.transpose() - A).norm(), 1e-5f * A.norm());
}

}  // namespace
}  // namespace rocket::mpc
