// Generated Jacobians and Hessian of the continuous model against finite differences.
#include <gtest/gtest.h>

#include <random>

#include "firmware/model/continuous_model.hpp"
#include "tests/model/model_test_util.hpp"

namespace rocket::model::test {
namespace {

constexpr int kPoints = 300;
constexpr double kTol = 1e-7;

TEST(ModelContinuousDerivatives, JacobiansMatchCentralDifferences) {
  std::mt19937_64 rng(20240601);
  double worst = 0.0;
  for (int n = 0; n < kPoints; ++n) {
    const EvalPoint pt = random_point(rng);
    State<double> f;
    StateJacobian<double> A;
    InputJacobian<double> B;
    continuous_jacobians(pt.s, pt.u, pt.p, f, A, B);
    EXPECT_EQ(f, continuous_dynamics(pt.s, pt.u, pt.p));  // same operations, bitwise equal

    auto g = [&](const Eigen::Matrix<double, kNz, 1>& z) {
      return continuous_dynamics<double>(z.head<kNx>(), z.tail<kNu>(), pt.p);
    };
    const StateInputJacobian<double> fd = central_difference<kNx>(g, stack(pt.s, pt.u));
    StateInputJacobian<double> AB;
    AB << A, B;
    const double err = max_rel_error(AB, fd);
    worst = std::max(worst, err);
    ASSERT_LE(err, kTol) << "point " << n << "\nAB=\n" << AB << "\nFD=\n" << fd;
  }
  RecordProperty("worst_rel_error", std::to_string(worst));
}

TEST(ModelContinuousDerivatives, ParameterJacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(20261220);
  double worst = 0.0;
  for (int n = 0; n < kPoints; ++n) {
    const EvalPoint pt = random_point(rng);
    const ParameterJacobian<double> P = continuous_parameter_jacobian(pt.s, pt.u, pt.p);
    auto g = [&](const ModelParams<double>& p) { return continuous_dynamics<double>(pt.s, pt.u, p); };
    const ParameterJacobian<double> fd = central_difference<kNx>(g, pt.p);
    const double err = max_rel_error(P, fd);
    worst = std::max(worst, err);
    ASSERT_LE(err, kTol) << "point " << n << "\nP=\n" << P << "\nFD=\n" << fd;
  }
  RecordProperty("worst_rel_error", std::to_string(worst));
}

TEST(ModelContinuousDerivatives, HessianMatchesDifferencesOfLambdaTransposedJacobian) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n = 0; n < kPoints; ++n) {
    const EvalPoint pt = random_point(rng);
    State<double> lambda;
    for (int i = 0; i < kNx; ++i) lambda[i] = 10.0 * normal(rng);

    const StateInputHessian<double> H = continuous_lagrangian_hessian(pt.s, pt.u, pt.p, lambda);
    EXPECT_EQ((H - H.transpose()).cwiseAbs().maxCoeff(), 0.0) << "point " << n;

    // Gradient of lambda^T f: [A B]^T lambda.
    auto grad = [&](const Eigen::Matrix<double, kNz, 1>& z) {
      State<double> f;
      StateJacobian<double> A;
      InputJacobian<double> B;
      continuous_jacobians<double>(z.head<kNx>(), z.tail<kNu>(), pt.p, f, A, B);
      Eigen::Matrix<double, kNz, 1> gz;
      gz << A.transpose() * lambda, B.transpose() * lambda;
      return gz;
    };
    const StateInputHessian<double> fd = central_difference<kNz>(grad, stack(pt.s, pt.u));
    ASSERT_LE(max_rel_error(H, fd), kTol) << "point " << n << "\nH=\n" << H << "\nFD=\n" << fd;
  }
}

TEST(ModelContinuousDerivatives, ForwardSensitivityProductEqualsJacobianProductAndHeldVariants) {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n = 0; n < 100; ++n) {
    const EvalPoint pt = random_point(rng);
    StateInputJacobian<double> S;
    for (int j = 0; j < kNz; ++j)
      for (int i = 0; i < kNx; ++i) S(i, j) = normal(rng);
    State<double> f;
    StateInputJacobian<double> dS;
    gen::dynamics_forward_sensitivity(pt.s.data(), pt.u.data(), pt.p.data(), S.data(), f.data(), dS.data());
    StateJacobian<double> A;
    InputJacobian<double> B;
    State<double> f2;
    continuous_jacobians(pt.s, pt.u, pt.p, f2, A, B);
    StateInputJacobian<double> expected = A * S;
    expected.rightCols<kNu>() += B;
    EXPECT_LE(max_rel_error(dS, expected), 1e-14) << "point " << n;
    EXPECT_EQ(f, f2) << "point " << n;

    // The held-input variants perform the same operations: bitwise equal.
    double w[gen::kForwardSensitivityHeldTerms];
    gen::dynamics_forward_sensitivity_held_terms(pt.u.data(), pt.p.data(), w);
    State<double> f_held;
    StateInputJacobian<double> dS_held;
    gen::dynamics_forward_sensitivity_held(pt.s.data(), pt.u.data(), pt.p.data(), w, S.data(), f_held.data(),
                                           dS_held.data());
    EXPECT_EQ(f_held, f) << "point " << n;
    EXPECT_EQ(dS_held, dS) << "point " << n;
    double wd[gen::kDynamicsHeldTerms];
    gen::dynamics_held_terms(pt.u.data(), pt.p.data(), wd);
    gen::dynamics_held(pt.s.data(), pt.u.data(), pt.p.data(), wd, f_held.data());
    EXPECT_EQ(f_held, f) << "point " << n;
  }
}

}  // namespace
}  // namespace rocket::model::test
