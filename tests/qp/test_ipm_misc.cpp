// IPM: infeasible hard problem made feasible by soft rows, float instantiation, warm start on a random problem,
// a nonconvex QP solved with the per-iteration inertia correction (which leaves a convex solve unchanged), status strings.
#include "tests/qp/ipm_test_util.hpp"

namespace rocket::qp::test {
namespace {

// Hard state bound that no input can satisfy at stage 1 (p1 = p0 + v0 regardless of u).
template <typename Dims>
OcpQpData<double, Dims> unreachable_bound_problem(bool soft) {
  OcpQpData<double, Dims> d;
  for (std::size_t k = 0; k < 10; ++k) {
    d.A[k] << 1.0, 1.0, 0.0, 1.0;
    d.B[k] << 0.0, 1.0;
    d.R[k](0, 0) = 1.0;
    d.Q[k] = Eigen::Matrix2d::Identity();
    d.lbu[k](0) = -1.0;
    d.ubu[k](0) = 1.0;
  }
  d.Q[10] = Eigen::Matrix2d::Identity();
  d.idxbx = {0};
  d.soft_bx = {soft};
  for (std::size_t k = 0; k <= 10; ++k) {
    d.ubx[k](0) = 1.0;
    d.Zu_bx[k](0) = 100.0;
    d.zu_bx[k](0) = 10.0;
  }
  d.x0 << 0.0, 10.0;
  return d;
}

TEST(QpIpm, HardInfeasibleBecomesFeasibleWithSoftConstraints) {
  using Dims = OcpQpDims<2, 1, 10, 1, 0>;
  Solver<Dims> hard;
  const QpStatus st = hard.solve(unreachable_bound_problem<Dims>(false), default_settings<double>());
  EXPECT_EQ(st, QpStatus::Infeasible) << to_string(st);
  std::printf("hard-infeasible problem: %s after %d iterations\n", to_string(st), hard.sol->iterations);
  EXPECT_TRUE(all_finite(*hard.sol));

  const auto d = unreachable_bound_problem<Dims>(true);
  Solver<Dims> soft;
  ASSERT_EQ(soft.solve(d, tight_settings()), QpStatus::Solved);
  EXPECT_GT(soft.sol->su_bx[1](0), 1.0);  // the bound is violated by the slack
  const KktErrors e = kkt_errors(d, *soft.sol);
  EXPECT_LT(e.max(), 1e-8);
  EXPECT_GE(e.violated_soft, 1);
  const Eigen::VectorXd y = dense_ipm(build_dense(d));
  EXPECT_LT(primal_deviation(*soft.sol, y), 1e-6);
}

TEST(QpIpm, FloatSolvesWellScaledProblemToFloatPrecision) {
  using Dims = OcpQpDims<4, 2, 20, 2, 2>;
  auto d = random_ocp<Dims>(901u);
  random_general_rows(d, 902u);
  d.idxbx = {0, 2};
  d.soft_bx = {false, true};
  d.soft_g = {true, false};
  d.x0 << 0.5, -0.3, 0.2, 0.1;
  for (auto& l : d.lbu) l.setConstant(-0.3);
  for (auto& l : d.ubu) l.setConstant(0.3);
  for (std::size_t k = 0; k <= 20; ++k) {
    d.lbx[k] << -2.0, -0.05;
    d.ubx[k] << 2.0, 0.05;
    d.lg[k] << -1.0, -2.0;
    d.ug[k] << 1.0, 2.0;
  }
  set_soft_weights(d, 10.0, 1.0);
  Solver<Dims> ref;
  ASSERT_EQ(ref.solve(d, tight_settings()), QpStatus::Solved);
  ASSERT_GT(kkt_errors(d, *ref.sol).active, 5);

  const auto f = to_float(d);
  auto ipm = std::make_unique<OcpQpIpm<float, Dims>>();
  auto sol = std::make_unique<OcpQpSolution<float, Dims>>();
  ASSERT_EQ(test::compiled_solve(*ipm, f, default_settings<float>(), *sol), QpStatus::Solved);
  double dev = 0.0;
  for (std::size_t k = 0; k < 20; ++k) {
    dev = std::max(dev, (sol->u[k].cast<double>() - ref.sol->u[k]).lpNorm<Eigen::Infinity>());
    dev = std::max(dev, (sol->x[k + 1].cast<double>() - ref.sol->x[k + 1]).lpNorm<Eigen::Infinity>());
  }
  std::printf("float: %d iterations, max deviation from double %.2e  res %.2e %.2e %.2e %.2e\n", sol->iterations, dev,
              double(sol->res_stationarity), double(sol->res_equality), double(sol->res_inequality),
              double(sol->res_complementarity));
  // default_settings<float>() stops at scaled residuals of 1e-5 (stationarity, equality, inequality) and 1e-6
  // (complementarity). A point whose stationarity residual is r lies within r / lambda_min(H) of the solution
  // of a strongly convex QP, and random_ocp's stage Hessians have lambda_min >= 0.2 (W W' / nz + 0.2 I):
  // 1e-5 / 0.2 = 5e-5 at a unit residual scale; the data's own rounding to float (6e-8 relative) moves the
  // solution by 6e-8 x the KKT conditioning on top. The bound is twice that 5e-5. Not derived: the residual
  // scale (max(1, |g|, |H z|, |pi|, ...), not printed) and the offset of weakly active rows (the barrier keeps
  // them ~mu / lambda from their bounds); the last iteration lands below the tolerances (printed above; the
  // last host-release run: stationarity 1.2e-6, deviation 6.8e-5), so the margin is about 1.5 x.
  EXPECT_LT(dev, 1e-4);
  // The objective: at a primal-dual point it is off by the duality gap, the sum of lam t over the ~330
  // inequality and slack sides (each <= 1e-6 x the residual scale), plus the residuals times |z|; 1e-5
  // relative is the float tolerance. Not derived either (neither the objective nor that scale is printed).
  EXPECT_LT(std::fabs(double(sol->objective) - ref.sol->objective), 1e-5 * std::max(1.0, std::fabs(ref.sol->objective)));
  EXPECT_TRUE(sol->x.back().allFinite());
}

TEST(QpIpm, WarmStartFromNearbyRandomProblem) {
  using Dims = OcpQpDims<4, 2, 20, 2, 2>;
  auto d = random_ocp<Dims>(1001u);
  random_general_rows(d, 1002u);
  d.idxbx = {0, 1};
  d.soft_g = {true, true};
  set_soft_weights(d, 10.0, 1.0);
  d.x0 << 0.5, -0.3, 0.2, 0.1;
  for (auto& l : d.lbu) l.setConstant(-0.3);
  for (auto& l : d.ubu) l.setConstant(0.3);
  for (std::size_t k = 0; k <= 20; ++k) {
    d.lbx[k].setConstant(-0.6);
    d.ubx[k].setConstant(0.6);
    d.lg[k].setConstant(-0.5);
    d.ug[k].setConstant(0.5);
  }
  Solver<Dims> s;
  ASSERT_EQ(s.solve(d, default_settings<double>()), QpStatus::Solved);
  auto d2 = d;
  d2.x0 += Eigen::Vector4d(0.01, -0.02, 0.01, 0.0);
  for (auto& qk : d2.q) qk *= 1.01;
  Solver<Dims> cold;
  ASSERT_EQ(cold.solve(d2, default_settings<double>()), QpStatus::Solved);
  auto st = default_settings<double>();
  st.warm_start = true;
  ASSERT_EQ(s.solve(d2, st), QpStatus::Solved);
  std::printf("random nearby problem: cold %d iterations, warm %d iterations\n", cold.sol->iterations,
              s.sol->iterations);
  EXPECT_LT(s.sol->iterations, cold.sol->iterations);
}

// Concave (R = -1, Q = -0.5 I) with random linear terms, inputs in [-1, 1], states in [-1, 1]^2 (hard):
// the reduced Hessian is indefinite, and only the bounds' barrier curvature makes a solution a minimum.
template <typename Dims>
OcpQpData<double, Dims> concave_box_problem() {
  OcpQpData<double, Dims> d;
  std::mt19937 rng(77u);
  std::uniform_real_distribution<double> lin(-0.5, 0.5);
  for (std::size_t k = 0; k < 10; ++k) {
    d.A[k] << 1.0, 0.1, 0.0, 1.0;
    d.B[k] << 0.0, 0.1;
    d.R[k](0, 0) = -1.0;
    d.r[k](0) = lin(rng);
    d.Q[k] = -0.5 * Eigen::Matrix2d::Identity();
    d.q[k] << lin(rng), lin(rng);
    d.lbu[k](0) = -1.0;
    d.ubu[k](0) = 1.0;
  }
  d.Q[10] = -0.5 * Eigen::Matrix2d::Identity();
  d.idxbx = {0, 1};
  for (std::size_t k = 0; k <= 10; ++k) {
    d.lbx[k].setConstant(-1.0);
    d.ubx[k].setConstant(1.0);
  }
  d.x0 << 0.5, -0.2;
  return d;
}

TEST(QpIpm, InertiaCorrectionSolvesANonconvexQp) {
  using Dims = OcpQpDims<2, 1, 10, 2, 0>;
  const auto d = concave_box_problem<Dims>();
  Solver<Dims> plain;
  const QpStatus st_plain = plain.solve(d, tight_settings());
  std::printf("concave QP, pivots replaced: %s after %d iterations\n", to_string(st_plain), plain.sol->iterations);
  EXPECT_NE(st_plain, QpStatus::Solved) << "the test problem does not need the inertia correction";

  auto s = tight_settings();
  s.inertia_shift = 1e-4;
  Solver<Dims> corrected;
  ASSERT_EQ(corrected.solve(d, s), QpStatus::Solved);
  std::printf("with the inertia correction: solved after %d iterations, last shift %.1e\n", corrected.sol->iterations,
              corrected.ipm->last_inertia_shift());
  const KktErrors e = kkt_errors(d, *corrected.sol);
  EXPECT_LT(e.stationarity, 1e-8);
  EXPECT_LT(e.primal, 1e-8);
  EXPECT_LT(e.dual, 1e-8);
  EXPECT_LT(e.complementarity, 1e-8);
  EXPECT_GE(e.active, 5);
  // The last iterations are Newton steps of the unmodified matrix (the barrier curvature of the active
  // bounds has made it positive definite on the null space of the dynamics): a strict local minimum.
  EXPECT_EQ(corrected.ipm->last_pivot_fallbacks(), 0);
  EXPECT_EQ(corrected.ipm->last_inertia_shift(), 0.0);
}

TEST(QpIpm, InertiaCorrectionLeavesAConvexSolveUnchanged) {
  using Dims = OcpQpDims<4, 2, 20, 2, 2>;
  auto d = random_ocp<Dims>(1101u);
  random_general_rows(d, 1102u);
  d.idxbx = {0, 1};
  d.x0 << 0.5, -0.3, 0.2, 0.1;
  for (auto& l : d.lbu) l.setConstant(-0.3);
  for (auto& l : d.ubu) l.setConstant(0.3);
  Solver<Dims> off;
  ASSERT_EQ(off.solve(d, default_settings<double>()), QpStatus::Solved);
  auto s = default_settings<double>();
  s.inertia_shift = 1e-4;
  Solver<Dims> on;
  ASSERT_EQ(on.solve(d, s), QpStatus::Solved);
  EXPECT_EQ(on.sol->iterations, off.sol->iterations);
  for (std::size_t k = 0; k < 20; ++k) EXPECT_EQ(on.sol->u[k], off.sol->u[k]) << "k = " << k;
  EXPECT_EQ(on.ipm->pivot_fallbacks(), 0);
}

TEST(QpIpm, StatusStringsAndDefaults) {
  EXPECT_STREQ(to_string(QpStatus::Solved), "solved");
  EXPECT_STREQ(to_string(QpStatus::MaxIterations), "max_iterations");
  EXPECT_STREQ(to_string(QpStatus::MinStep), "min_step");
  EXPECT_STREQ(to_string(QpStatus::NonFinite), "non_finite");
  EXPECT_STREQ(to_string(QpStatus::Infeasible), "infeasible");
  EXPECT_STREQ(to_string(QpStatus::InvalidInput), "invalid_input");
  const auto sd = default_settings<double>();
  const auto sf = OcpQpSettings<float>::default_settings();
  EXPECT_FALSE(sd.warm_start);
  EXPECT_GT(sd.max_iterations, 10);
  EXPECT_GT(sf.tol_stationarity, sd.tol_stationarity);
}

}  // namespace
}  // namespace rocket::qp::test
