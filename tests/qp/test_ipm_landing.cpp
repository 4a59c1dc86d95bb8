// IPM on the landing QP (N = 100): inactive-constraint solve vs dense KKT, cold start, iteration cap, warm start, x0 and
// dynamics-offset sensitivities.
#include <cmath>

#include "tests/qp/ipm_test_util.hpp"

namespace rocket::qp::test {
namespace {

TEST(QpIpm, InactiveInequalitiesEqualDenseKktSolution) {
  using Dims = OcpQpDims<6, 2, 100, 2, 2>;
  auto d = random_ocp<Dims>(101u);
  random_general_rows(d, 102u);
  d.idxbx = {1, 4};
  for (auto& l : d.lbu) l.setConstant(-1e3);
  for (auto& l : d.ubu) l.setConstant(1e3);
  for (std::size_t k = 0; k <= 100; ++k) {
    d.lbx[k].setConstant(-1e3);
    d.ubx[k].setConstant(1e3);
    d.lg[k].setConstant(-1e3);
    d.ug[k].setConstant(1e3);
  }
  Solver<Dims> s;
  ASSERT_EQ(s.solve(d, tight_settings()), QpStatus::Solved);
  const DenseQp qp = build_dense(d);
  const Eigen::VectorXd y = dense_eq_solve(qp);
  EXPECT_LT(primal_deviation(*s.sol, y), 1e-8);
  const KktErrors e = kkt_errors(d, *s.sol);
  EXPECT_LT(e.max(), 1e-8);
  EXPECT_EQ(e.active, 0);
}

TEST(QpIpm, LandingSmallMatchesDenseIpm) {
  using Dims = OcpQpDims<6, 2, 20, 2, 2>;
  solve_and_check(landing_ocp<Dims>(reference_x0()), 10, 1);
}

// Cold start on the full-size landing QP: states of order 1000 m, thrust in [0, 600] N, nozzle in
// [-0.4, 0.4] rad, large initial residuals.
TEST(QpIpm, LandingColdStartFullHorizon) {
  using Dims = OcpQpDims<6, 2, 100, 2, 2>;
  Eigen::Matrix<double, 6, 1> far;
  far << -500.0, 1200.0, 0.5, 20.0, -30.0, 0.1;
  for (const auto& x0 : {reference_x0(), far}) {
    const auto d = landing_ocp<Dims>(x0);
    Solver<Dims> s;
    ASSERT_EQ(s.solve(d, tight_settings()), QpStatus::Solved);
    const KktErrors e = kkt_errors(d, *s.sol);
    EXPECT_LT(e.max(), 1e-8);
    EXPECT_GT(e.active, 50);
    EXPECT_LE(s.sol->iterations, 40);
    std::printf("landing cold start from x0 = (%.0f, %.0f, ...): %d iterations\n", x0(0), x0(1),
                s.sol->iterations);
    // the default tolerances also converge
    Solver<Dims> s2;
    EXPECT_EQ(s2.solve(d, default_settings<double>()), QpStatus::Solved);
  }
}

TEST(QpIpm, IterationCapReturnsMaxIterationsWithFiniteSolution) {
  using Dims = OcpQpDims<6, 2, 100, 2, 2>;
  const auto d = landing_ocp<Dims>(reference_x0());
  Solver<Dims> s;
  auto st = default_settings<double>();
  st.max_iterations = 3;
  EXPECT_EQ(s.solve(d, st), QpStatus::MaxIterations);
  EXPECT_EQ(s.sol->iterations, 3);
  EXPECT_TRUE(all_finite(*s.sol));
  st.max_iterations = 0;
  EXPECT_EQ(s.solve(d, st), QpStatus::MaxIterations);
  EXPECT_TRUE(all_finite(*s.sol));
}

// Receding horizon: after one closed-loop step the shifted previous solution (primal and dual)
// warm-starts the next QP.
TEST(QpIpm, WarmStartFromShiftedSolutionNeedsFewerIterations) {
  using Dims = OcpQpDims<6, 2, 100, 2, 2>;
  for (const bool tight : {false, true}) {
    const OcpQpSettings<double> base = tight ? tight_settings() : default_settings<double>();
    auto d = landing_ocp<Dims>(reference_x0());
    Solver<Dims> s;
    ASSERT_EQ(s.solve(d, base), QpStatus::Solved);
    int cold_total = 0, warm_total = 0;
    for (int step = 0; step < 10; ++step) {
      d.x0 = d.A[0] * d.x0 + d.B[0] * s.sol->u[0] + d.b[0];
      Solver<Dims> cold;
      ASSERT_EQ(cold.solve(d, base), QpStatus::Solved);
      s.sol->shift();
      auto st = base;
      st.warm_start = true;
      ASSERT_EQ(s.solve(d, st), QpStatus::Solved);
      EXPECT_LT(s.sol->iterations, cold.sol->iterations) << "step " << step;
      if (tight) {
        EXPECT_LT(kkt_errors(d, *s.sol).max(), 1e-8);
        Eigen::VectorXd y(100 * 8);
        for (std::size_t k = 0; k < 100; ++k) {
          y.segment(static_cast<Eigen::Index>(k) * 8, 2) = cold.sol->u[k];
          y.segment(static_cast<Eigen::Index>(k) * 8 + 2, 6) = cold.sol->x[k + 1];
        }
        EXPECT_LT(primal_deviation(*s.sol, y), 1e-6);
      }
      cold_total += cold.sol->iterations;
      warm_total += s.sol->iterations;
    }
    std::printf("landing N=100, 10 receding-horizon steps (tol %.0e): cold %d iterations, warm %d iterations\n",
                base.tol_stationarity, cold_total, warm_total);
  }
}

// The sensitivity tests' QP: random landing-sized data with every row bounded at +-100, far from the
// solution, so that no row is active.
using SensitivityDims = OcpQpDims<6, 2, 100, 2, 2>;
OcpQpData<double, SensitivityDims> inactive_row_qp() {
  auto d = random_ocp<SensitivityDims>(1101u);
  random_general_rows(d, 1102u);
  for (auto& l : d.lbu) l.setConstant(-1e2);
  for (auto& l : d.ubu) l.setConstant(1e2);
  for (std::size_t k = 0; k < d.lbx.size(); ++k) {
    d.lbx[k].setConstant(-1e2);
    d.ubx[k].setConstant(1e2);
    d.lg[k].setConstant(-1e2);
    d.ug[k].setConstant(1e2);
  }
  return d;
}

// Largest deviation err of a sensitivity (du, dx) from the central difference of the solutions sp, sm at
// +- eps along its direction, and the largest |entry| scale of that difference (both raised, never lowered).
void central_difference_deviation(const OcpQpSolution<double, SensitivityDims>& sp,
                                  const OcpQpSolution<double, SensitivityDims>& sm, double eps,
                                  const std::array<Eigen::Matrix<double, 2, 1>, 100>& du,
                                  const std::array<Eigen::Matrix<double, 6, 1>, 101>& dx, double& err, double& scale) {
  for (std::size_t k = 0; k < du.size(); ++k) {
    const Eigen::Vector2d fd_u = (sp.u[k] - sm.u[k]) / (2 * eps);
    const Eigen::Matrix<double, 6, 1> fd_x = (sp.x[k + 1] - sm.x[k + 1]) / (2 * eps);
    err = std::max({err, (fd_u - du[k]).lpNorm<Eigen::Infinity>(), (fd_x - dx[k + 1]).lpNorm<Eigen::Infinity>()});
    scale = std::max({scale, fd_u.lpNorm<Eigen::Infinity>(), fd_x.lpNorm<Eigen::Infinity>()});
  }
}

TEST(QpIpm, X0SensitivityMatchesFiniteDifferences) {
  using Dims = SensitivityDims;
  constexpr std::size_t Ns = 100;
  auto d = inactive_row_qp();
  Solver<Dims> s;
  ASSERT_EQ(s.solve(d, tight_settings()), QpStatus::Solved);
  ASSERT_EQ(kkt_errors(d, *s.sol).active, 0);
  Eigen::Matrix<double, 6, 1> dx0;
  dx0 << 0.3, -0.2, 0.5, 0.1, -0.4, 0.25;
  std::array<Eigen::Matrix<double, 2, 1>, Ns> du;
  std::array<Eigen::Matrix<double, 6, 1>, Ns + 1> dx;
  s.ipm->x0_sensitivity(dx0, du, dx);
  EXPECT_LT((s.ipm->feedback_gain0() * dx0 - du[0]).norm(), 1e-12);

  const double eps = 1e-4;
  auto dp = d, dm = d;
  dp.x0 += eps * dx0;
  dm.x0 -= eps * dx0;
  Solver<Dims> sp, sm;
  ASSERT_EQ(sp.solve(dp, tight_settings()), QpStatus::Solved);
  ASSERT_EQ(sm.solve(dm, tight_settings()), QpStatus::Solved);
  double err = 0.0, scale = 1e-3;
  central_difference_deviation(*sp.sol, *sm.sol, eps, du, dx, err, scale);
  // No row is active, so the exact solution is affine in x0 and the central difference exact; what remains is
  // each solve's distance from its exact solution, ~1e-10 |z| at its tolerance (1e-10, relative) for this
  // well-conditioned QP, divided by the step 2 eps: 2 x 1e-10 / (2 x 1e-4) = 1e-6 |z|, 1e-6 of the scale as
  // |z| and the sensitivity are both O(1) on random_ocp's data. The barrier of the inactive rows (+-100,
  // mu ~1e-10) bends the solution by far less.
  EXPECT_LT(err / scale, 1e-6);
  EXPECT_EQ(dx[0], dx0);
}

// The response to a shift db of the dynamics offsets (the full SQP's second-order correction), on the same
// inactive-row QP as above: against central differences of two solves with b +- eps db.
TEST(QpIpm, OffsetSensitivityMatchesFiniteDifferences) {
  using Dims = SensitivityDims;
  constexpr std::size_t Ns = 100;
  auto d = inactive_row_qp();
  Solver<Dims> s;
  std::array<Eigen::Matrix<double, 6, 1>, Ns> db;
  for (auto& v : db) v.setZero();
  std::array<Eigen::Matrix<double, 2, 1>, Ns> du;
  std::array<Eigen::Matrix<double, 6, 1>, Ns + 1> dx;
  EXPECT_FALSE(s.ipm->offset_sensitivity(db, du, dx));  // no factorization before a solve
  ASSERT_EQ(s.solve(d, tight_settings()), QpStatus::Solved);
  ASSERT_EQ(kkt_errors(d, *s.sol).active, 0);
  for (std::size_t k = 0; k < Ns; ++k)
    for (int i = 0; i < 6; ++i) db[k](i) = 0.1 * std::sin(0.7 * static_cast<double>(k) + 1.3 * i);
  ASSERT_TRUE(s.ipm->offset_sensitivity(db, du, dx));

  const double eps = 1e-4;
  auto dp = d, dm = d;
  for (std::size_t k = 0; k < Ns; ++k) {
    dp.b[k] += eps * db[k];
    dm.b[k] -= eps * db[k];
  }
  Solver<Dims> sp, sm;
  ASSERT_EQ(sp.solve(dp, tight_settings()), QpStatus::Solved);
  ASSERT_EQ(sm.solve(dm, tight_settings()), QpStatus::Solved);
  double err = 0.0, scale = 1e-3;
  central_difference_deviation(*sp.sol, *sm.sol, eps, du, dx, err, scale);
  // The same bound as X0SensitivityMatchesFiniteDifferences: the solution is affine in b while no row is
  // active, so only each solve's distance from its exact solution remains (1e-6 of the scale).
  EXPECT_LT(err / scale, 1e-6);
  EXPECT_TRUE(dx[0].isZero(0.0));
}

}  // namespace
}  // namespace rocket::qp::test
