// Full condensing (firmware/qp/full_condensing.hpp) + dense IPM (firmware/qp/dense_ipm.hpp): the
// dense QP in the inputs, solved and expanded back, gives the stage-wise solution of OcpQpIpm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "firmware/qp/full_condensing.hpp"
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
  ASSERT_EQ(fc->solve(d, tight_settings(), *sol), QpStatus::Solved);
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
  ASSERT_EQ(fc->solve(d, s, *warm), QpStatus::Solved);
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
  ASSERT_EQ(fc->solve(d, tight_settings(), *sol), QpStatus::Solved);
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
TEST(QpFullCondensing, CondensedDataStructure) {
  const Data d = mixed_problem(951u);
  using FC = FullCondenser<double, Dims>;
  auto c = std::make_unique<FC>();
  auto dd = std::make_unique<FC::DenseData>();
  ASSERT_TRUE(c->condense(d, *dd));
  static_assert(FC::NV == 40 && FC::NC == 21 * 2 + 20 * 2, "dense sizes");
  // cost of an input sequence by simulation (no slacks)
  auto cost = [&](const Eigen::Matrix<double, 40, 1>& v) {
    auto s = std::make_unique<Sol>();
    s->x[0] = d.x0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(kN); ++k) {
      s->u[k] = v.segment<2>(2 * static_cast<int>(k));
      s->x[k + 1] = d.A[k] * s->x[k] + d.B[k] * s->u[k] + d.b[k];
    }
    return ocp_qp_objective(d, *s);
  };
  Eigen::Matrix<double, 40, 1> v = Eigen::Matrix<double, 40, 1>::Constant(0.1);
  const double f0 = cost(v);
  double herr = 0.0, gerr = 0.0;
  for (int i = 0; i < 40; i += 7) {
    Eigen::Matrix<double, 40, 1> vi = v;
    vi(i) += 1.0;
    const double fi = cost(vi);
    for (int j = 0; j < 40; j += 5) {
      Eigen::Matrix<double, 40, 1> vj = v, vij = vi;
      vj(j) += 1.0;
      vij(j) += 1.0;
      herr = std::max(herr, std::fabs(cost(vij) - fi - cost(vj) + f0 - dd->H()(i, j)));
    }
    // gradient at v: f(v + e_i) - f(v) = (H v + g)_i + 0.5 H_ii
    const double gi = (dd->H() * v + dd->g)(i) + 0.5 * dd->H()(i, i);
    gerr = std::max(gerr, std::fabs(fi - f0 - gi));
  }
  EXPECT_LT(herr, 1e-9 * std::max(1.0, std::fabs(f0)));
  EXPECT_LT(gerr, 1e-9 * std::max(1.0, std::fabs(f0)));
  for (int r = 0; r < FC::NC; ++r) {
    const int n = dd->len[static_cast<std::size_t>(r)];
    EXPECT_EQ(dd->C().row(r).tail(40 - n).norm(), 0.0);
  }
}

TEST(QpFullCondensing, InvalidInputIsRejected) {
  Data d = mixed_problem(941u);
  auto fc = std::make_unique<FullCondensingQpSolver<double, Dims>>();
  auto sol = std::make_unique<Sol>();
  d.idxbx[1] = 7;
  EXPECT_EQ(fc->solve(d, tight_settings(), *sol), QpStatus::InvalidInput);
  EXPECT_EQ(sol->iterations, 0);
  d = mixed_problem(941u);
  d.lbx[6](1) = 5.0;  // lb > ub on a hard state bound
  EXPECT_EQ(fc->solve(d, tight_settings(), *sol), QpStatus::InvalidInput);
  d = mixed_problem(941u);
  d.B[3](0, 0) = test::kNaN;
  EXPECT_EQ(fc->solve(d, tight_settings(), *sol), QpStatus::InvalidInput);
  d = mixed_problem(941u);
  d.Zl_g[2](0) = -1.0;  // negative soft weight
  EXPECT_EQ(fc->solve(d, tight_settings(), *sol), QpStatus::InvalidInput);
}

}  // namespace
}  // namespace rocket::qp
