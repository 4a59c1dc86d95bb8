// RK4 discrete model: sensitivities and Lagrangian Hessian against finite differences of the
// step itself, consistency of the variants, and the fourth-order convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "tests/model/model_test_util.hpp"

namespace rocket::model::test {
namespace {

constexpr int kPoints = 100;
constexpr double kTol = 1e-7;

template <int M>
void check_sensitivities(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> step(0.01, 0.2);
  for (int n = 0; n < kPoints; ++n) {
    const EvalPoint pt = random_point(rng);
    const double h = step(rng);
    State<double> s_next;
    StateJacobian<double> A;
    InputJacobian<double> B;
    rk4_step_with_sensitivities<M>(pt.s, pt.u, pt.p, h, s_next, A, B);

    // The plain step gives bitwise the same successor (same operations in the same order).
    ASSERT_EQ(s_next, rk4_step<M>(pt.s, pt.u, pt.p, h)) << "point " << n;

    // The [A B] overload agrees exactly with the split one.
    State<double> s_next2;
    StateInputJacobian<double> AB;
    rk4_step_with_sensitivities<M>(pt.s, pt.u, pt.p, h, s_next2, AB);
    ASSERT_EQ(s_next2, s_next);
    ASSERT_EQ(AB.leftCols<kNx>(), A);
    ASSERT_EQ(AB.rightCols<kNu>(), B);

    auto g = [&](const Eigen::Matrix<double, kNz, 1>& z) {
      return rk4_step<M, double>(z.head<kNx>(), z.tail<kNu>(), pt.p, h);
    };
    const StateInputJacobian<double> fd = central_difference<kNx>(g, stack(pt.s, pt.u));
    ASSERT_LE(max_rel_error(AB, fd), kTol) << "M=" << M << " point " << n << " h=" << h << "\nAB=\n"
                                           << AB << "\nFD=\n"
                                           << fd;
  }
}

TEST(ModelRk4Sensitivities, OneSubstepMatchesCentralDifferences) { check_sensitivities<1>(11); }
TEST(ModelRk4Sensitivities, ThreeSubstepsMatchCentralDifferences) { check_sensitivities<3>(12); }

template <int M>
void check_lagrangian_hessian(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> step(0.01, 0.2);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n = 0; n < kPoints; ++n) {
    const EvalPoint pt = random_point(rng);
    const double h = step(rng);
    State<double> mu;
    for (int i = 0; i < kNx; ++i) mu[i] = 10.0 * normal(rng);

    StateInputHessian<double> H;
    rk4_step_lagrangian_hessian<M>(pt.s, pt.u, pt.p, h, mu, H);
    ASSERT_EQ(H, H.transpose()) << "point " << n;

    // Gradient of mu^T F: [A B]^T mu from the exact sensitivities.
    auto grad = [&](const Eigen::Matrix<double, kNz, 1>& z) {
      State<double> s_next;
      StateInputJacobian<double> AB;
      rk4_step_with_sensitivities<M, double>(z.head<kNx>(), z.tail<kNu>(), pt.p, h, s_next, AB);
      return Eigen::Matrix<double, kNz, 1>(AB.transpose() * mu);
    };
    const StateInputHessian<double> fd = central_difference<kNz>(grad, stack(pt.s, pt.u));
    ASSERT_LE(max_rel_error(H, fd), kTol) << "M=" << M << " point " << n << "\nH=\n" << H << "\nFD=\n" << fd;
  }
}

TEST(ModelRk4LagrangianHessian, OneSubstepMatchesDifferencesOfGradient) { check_lagrangian_hessian<1>(21); }
TEST(ModelRk4LagrangianHessian, ThreeSubstepsMatchDifferencesOfGradient) { check_lagrangian_hessian<3>(22); }

TEST(ModelRk4LagrangianHessian, IsLinearInTheMultipliers) {
  // With mu = 0 the Hessian vanishes; it is linear in mu.
  std::mt19937_64 rng(5);
  const EvalPoint pt = random_point(rng);
  State<double> mu1, mu2;
  mu1 << 1.0, -2.0, 3.0, 0.5, -0.25, 4.0;
  mu2 << -3.0, 1.0, 0.0, 2.0, 1.5, -1.0;
  const auto H0 = rk4_step_lagrangian_hessian<2>(pt.s, pt.u, pt.p, 0.1, State<double>::Zero().eval());
  EXPECT_EQ(H0.cwiseAbs().maxCoeff(), 0.0);
  const auto H1 = rk4_step_lagrangian_hessian<2>(pt.s, pt.u, pt.p, 0.1, mu1);
  const auto H2 = rk4_step_lagrangian_hessian<2>(pt.s, pt.u, pt.p, 0.1, mu2);
  const State<double> mu12 = 2.0 * mu1 - 0.5 * mu2;
  const auto H12 = rk4_step_lagrangian_hessian<2>(pt.s, pt.u, pt.p, 0.1, mu12);
  EXPECT_LE(max_rel_error(H12, (2.0 * H1 - 0.5 * H2).eval()), 1e-12);
}

// A piecewise-constant-input manoeuvre of 4 x 0.5 s with large rotation (alpha changes by
// several radians), integrated with M substeps per 0.5 s interval.
template <int M>
State<double> manoeuvre() {
  const ModelParams<double> p = model_parameters(reference_vehicle<double>());
  State<double> s;
  s << 0.0, 500.0, 0.5, 10.0, -20.0, 0.3;
  const double thrust[4] = {500.0, 200.0, 600.0, 100.0};
  const double nozzle[4] = {0.3, -0.35, 0.1, -0.2};
  for (int i = 0; i < 4; ++i) {
    Input<double> u;
    u << thrust[i], nozzle[i];
    s = rk4_step<M>(s, u, p, 0.5);
  }
  return s;
}

TEST(ModelRk4Convergence, HalvingTheStepDividesTheErrorBySixteen) {
  const State<double> reference = manoeuvre<2048>();
  const double e4 = (manoeuvre<4>() - reference).cwiseAbs().maxCoeff();
  const double e8 = (manoeuvre<8>() - reference).cwiseAbs().maxCoeff();
  const double e16 = (manoeuvre<16>() - reference).cwiseAbs().maxCoeff();
  const double e32 = (manoeuvre<32>() - reference).cwiseAbs().maxCoeff();
  RecordProperty("errors", std::to_string(e4) + " " + std::to_string(e8) + " " + std::to_string(e16) + " " +
                               std::to_string(e32));
  std::printf("RK4 error at hs = 0.125/0.0625/0.03125/0.015625 s: %.3e %.3e %.3e %.3e\n", e4, e8, e16, e32);
  std::printf("ratios: %.3f %.3f %.3f\n", e4 / e8, e8 / e16, e16 / e32);
  // The manoeuvre is non-trivial: the coarse error is far above rounding.
  EXPECT_GT(e4, 1e-6);
  // log2 of a ratio is the observed order: 16 -+ 0.5 is order 4 -+ 0.045 (orders 3 and 5 give 8 and 32). The
  // next term of the error expansion moves the ratio by O(hs) relative (15.986 at the coarsest hs); the
  // reference's own truncation is (32 / 2048)^4 = 6e-8 of e32, its rounding (a random walk over 8192
  // substeps of ~500 m states, ~6e-12 m) 2e-4 of e32 = 3.9e-8 m: neither comes near the 3 % allowed.
  EXPECT_NEAR(e4 / e8, 16.0, 0.5);
  EXPECT_NEAR(e8 / e16, 16.0, 0.5);
  EXPECT_NEAR(e16 / e32, 16.0, 0.5);
}

TEST(ModelRk4Substeps, MSubstepsEqualMStepsOfOneSubstep) {
  std::mt19937_64 rng(3);
  const EvalPoint pt = random_point(rng);
  State<double> s = pt.s;
  for (int i = 0; i < 3; ++i) s = rk4_step<1>(s, pt.u, pt.p, 0.05);
  EXPECT_LE(max_rel_error(rk4_step<3>(pt.s, pt.u, pt.p, 0.15), s), 1e-14);
}

}  // namespace
}  // namespace rocket::model::test
