// Full condensing (host_sim/qp_condensing/full_condensing.hpp) + dense IPM (dense_ipm.hpp there): the dense
// QP in the inputs, solved and expanded back, gives the stage-wise solution of OcpQpIpm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "host_sim/qp_condensing/full_condensing.hpp"
#include "tests/qp/condensing_test_util.hpp"

namespace rocket::qp {
namespace {

using namespace condensing_test;  // NOLINT

template <typename D>
void check_full_against_stagewise(const OcpQpData<double, D>& d, int min_active, int min_violated_soft) {
  using S = OcpQpSolution<double, D>;
  test::Solver<D> ref;
  ASSERT_EQ(ref.solve(d, tight_settings()), QpStatus::Solved);
  auto fc = std::make_unique<FullCondensingQpSolver<double, D>>();
  auto sol = std::make_unique<S>();
  ASSERT_EQ(test::compiled_solve(*fc, d, tight_settings(), *sol), QpStatus::Solved);
  EXPECT_GT(sol->iterations, 0);
  expect_same_solution(*sol, *ref.sol);
  const test::KktErrors e = test::kkt_errors(d, *sol);
  EXPECT_LT(e.max(), 1e-8);
  EXPECT_GE(e.active, min_active);
  EXPECT_GE(e.violated_soft, min_violated_soft);
  // warm start from the stage solution
  auto s = tight_settings();
  s.warm_start = true;
  auto warm = std::make_unique<S>(*ref.sol);
  ASSERT_EQ(test::compiled_solve(*fc, d, s, *warm), QpStatus::Solved);
  expect_same_solution(*warm, *ref.sol);
  EXPECT_LE(warm->iterations, sol->iterations);
}

TEST(QpFullCondensing, MixedConstraintsMatchStagewise) { check_full_against_stagewise(mixed_problem(901u), 10, 2); }

TEST(QpFullCondensing, SoftConstraintsMatchStagewise) { check_full_against_stagewise(soft_problem(911u), 10, 3); }

// Landing QP at N = 100 (200 x 200 condensed Hessian, 502 dense rows). Both solutions satisfy the
// scaled KKT conditions to ~1e-12, but this QP is badly conditioned in the inputs (thrust weight
// 1e-4, state response growing with k^2 over 100 stages): two solutions that accurate still
// differ by ~4e-8 relative to the solution scale (measured 2.6e-5 m on states of ~600 m), so the
// comparison is relative; the KKT conditions of the stage QP are checked to 1e-8 (independent
// checker).
TEST(QpFullCondensing, LandingQpMatchesStagewiseRelative) {
  using LD = OcpQpDims<6, 2, 100, 2, 2>;
  using S = OcpQpSolution<double, LD>;
  const auto d = test::landing_ocp<LD>(test::reference_x0());
  test::Solver<LD> ref;
  ASSERT_EQ(ref.solve(d, tight_settings()), QpStatus::Solved);
  auto fc = std::make_unique<FullCondensingQpSolver<double, LD>>();
  auto sol = std::make_unique<S>();
  ASSERT_EQ(test::compiled_solve(*fc, d, tight_settings(), *sol), QpStatus::Solved);
  double ps = 1.0, ds = 1.0;
  const double dp = std::max(max_diff(sol->x, ref.sol->x, ps), max_diff(sol->u, ref.sol->u, ps));
  const double dd = std::max({max_diff(sol->pi, ref.sol->pi, ds), max_diff(sol->lam_lbu, ref.sol->lam_lbu, ds),
                              max_diff(sol->lam_ubu, ref.sol->lam_ubu, ds), max_diff(sol->lam_lg, ref.sol->lam_lg, ds),
                              max_diff(sol->lam_ug, ref.sol->lam_ug, ds), max_diff(sol->lam_lbx, ref.sol->lam_lbx, ds),
                              max_diff(sol->lam_ubx, ref.sol->lam_ubx, ds)});
  std::printf("landing N=100 full vs stage-wise: primal %.3g (scale %.3g), dual %.3g (scale %.3g), it %d vs %d\n", dp,
              ps, dd, ds, sol->iterations, ref.sol->iterations);
  EXPECT_LT(dp / ps, 1e-7);
  EXPECT_LT(dd / ds, 1e-6);
  EXPECT_NEAR(sol->objective, ref.sol->objective, 1e-8 * std::fabs(ref.sol->objective));
  const test::KktErrors e = test::kkt_errors(d, *sol);
  std::printf("KKT of the expanded dense solution: stat %.3g primal %.3g dual %.3g comp %.3g\n", e.stationarity,
              e.primal, e.dual, e.complementarity);
  EXPECT_LT(e.max(), 1e-8);
}

// The condensed Hessian equals the dense Hessian of the stage QP in the inputs (finite check on
// a quadratic: f(v + e_i + e_j) - f(v + e_i) - f(v + e_j) + f(v) = H_ij), and rows have the
// documented zero pattern.
}  // namespace
}  // namespace rocket::qp
