// Interior-point QP solver: optimality (KKT) of the returned points, agreement with dense reference
// methods, status handling, warm start and x0 sensitivity.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "firmware/qp/ipm.hpp"
#include "firmware/qp/qp_dims.hpp"
#include "tests/qp/dense_reference.hpp"
#include "tests/qp/qp_test_problems.hpp"

namespace rocket::qp::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

OcpQpSettings<double> tight_settings() {
  auto s = default_settings<double>();
  s.tol_stationarity = s.tol_equality = s.tol_inequality = s.tol_complementarity = 1e-10;
  return s;
}

template <typename Dims>
struct Solver {
  std::unique_ptr<OcpQpIpm<double, Dims>> ipm = std::make_unique<OcpQpIpm<double, Dims>>();
  std::unique_ptr<OcpQpSolution<double, Dims>> sol = std::make_unique<OcpQpSolution<double, Dims>>();
  QpStatus solve(const OcpQpData<double, Dims>& d, const OcpQpSettings<double>& s) { return ipm->solve(d, s, *sol); }
};

template <typename Dims>
bool all_finite(const OcpQpSolution<double, Dims>& s) {
  bool ok = std::isfinite(s.objective);
  for (const auto& v : s.x) ok = ok && v.allFinite();
  for (const auto& v : s.u) ok = ok && v.allFinite();
  for (const auto& v : s.pi) ok = ok && v.allFinite();
  for (std::size_t k = 0; k < s.lam_lbx.size(); ++k)
    ok = ok && s.lam_lbx[k].allFinite() && s.lam_ubx[k].allFinite() && s.lam_lg[k].allFinite() &&
         s.lam_ug[k].allFinite() && s.sl_bx[k].allFinite() && s.su_g[k].allFinite();
  for (std::size_t k = 0; k < s.lam_lbu.size(); ++k) ok = ok && s.lam_lbu[k].allFinite() && s.lam_ubu[k].allFinite();
  return ok;
}

// Solve, check KKT to 1e-8, compare with the dense IPM to 1e-6; returns the solver for more checks.
template <typename Dims>
Solver<Dims> solve_and_check(const OcpQpData<double, Dims>& d, int min_active, int min_violated_soft = 0) {
  Solver<Dims> s;
  EXPECT_EQ(s.solve(d, tight_settings()), QpStatus::Solved);
  const KktErrors e = kkt_errors(d, *s.sol);
  EXPECT_LT(e.stationarity, 1e-8);
  EXPECT_LT(e.primal, 1e-8);
  EXPECT_LT(e.dual, 1e-8);
  EXPECT_LT(e.complementarity, 1e-8);
  EXPECT_GE(e.active, min_active) << "test problem does not exercise active constraints";
  EXPECT_GE(e.violated_soft, min_violated_soft);
  const DenseQp qp = build_dense(d);
  bool converged = false;
  const Eigen::VectorXd y = dense_ipm(qp, &converged);
  EXPECT_TRUE(converged);
  EXPECT_LT(primal_deviation(*s.sol, y), 1e-6);
  // objective of the dense QP (plus the constant x0 terms) equals the reported objective
  const double obj_dense = 0.5 * y.dot(qp.H * y) + qp.g.dot(y) + 0.5 * d.x0.dot(d.Q[0] * d.x0) + d.q[0].dot(d.x0);
  EXPECT_NEAR(s.sol->objective, obj_dense, 1e-6 * std::max(1.0, std::fabs(obj_dense)));
  EXPECT_TRUE(all_finite(*s.sol));
  return s;
}

template <typename Dims>
void set_soft_weights(OcpQpData<double, Dims>& d, double Z, double z) {
  for (std::size_t k = 0; k < d.Zl_bx.size(); ++k) {
    d.Zl_bx[k].setConstant(Z);
    d.Zu_bx[k].setConstant(Z);
    d.zl_bx[k].setConstant(z);
    d.zu_bx[k].setConstant(z);
    d.Zl_g[k].setConstant(Z);
    d.Zu_g[k].setConstant(Z);
    d.zl_g[k].setConstant(z);
    d.zu_g[k].setConstant(z);
  }
}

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

TEST(QpIpm, ActiveInputBounds) {
  using Dims = OcpQpDims<4, 2, 15, 0, 0>;
  auto d = random_ocp<Dims>(201u);
  for (auto& l : d.lbu) l.setConstant(-0.3);
  for (auto& l : d.ubu) l.setConstant(0.2);
  solve_and_check(d, 5);
}

TEST(QpIpm, ActiveOneSidedAndInfiniteInputBounds) {
  using Dims = OcpQpDims<4, 3, 15, 0, 0>;
  auto d = random_ocp<Dims>(202u);
  for (std::size_t k = 0; k < 15; ++k) {
    d.lbu[k] << -0.2, -test::kInf, -1e25;  // second lower side absent, third "infinite" by magnitude
    d.ubu[k] << test::kInf, 0.1, 1e20;
  }
  solve_and_check(d, 5);
}

TEST(QpIpm, ActiveStateBounds) {
  using Dims = OcpQpDims<4, 2, 15, 2, 0>;
  auto d = random_ocp<Dims>(301u);
  d.idxbx = {0, 2};
  d.x0.setConstant(0.2);
  for (std::size_t k = 0; k <= 15; ++k) {
    d.lbx[k] << -0.5, -0.4;
    d.ubx[k] << 0.5, 0.3;
  }
  solve_and_check(d, 5);
}

TEST(QpIpm, ActiveGeneralConstraints) {
  using Dims = OcpQpDims<4, 2, 15, 0, 2>;
  auto d = random_ocp<Dims>(401u);
  random_general_rows(d, 402u);
  d.x0.setConstant(0.1);
  for (std::size_t k = 0; k <= 15; ++k) {
    d.lg[k].setConstant(-0.4);
    d.ug[k].setConstant(0.3);
  }
  solve_and_check(d, 5);
}

TEST(QpIpm, SoftConstraintsSomeNecessarilyViolated) {
  using Dims = OcpQpDims<4, 2, 15, 2, 2>;
  auto d = random_ocp<Dims>(501u);
  random_general_rows(d, 502u);
  d.idxbx = {0, 3};
  d.soft_bx = {true, true};
  d.soft_g = {true, false};
  d.x0 << 2.0, -1.0, 0.5, 1.5;
  for (auto& l : d.lbu) l.setConstant(-0.5);
  for (auto& l : d.ubu) l.setConstant(0.5);
  for (std::size_t k = 0; k <= 15; ++k) {
    d.lbx[k] << -0.05, -0.1;  // x0 is far outside: the first stages must violate
    d.ubx[k] << 0.05, 0.1;
    d.lg[k] << -0.2, -test::kInf;
    d.ug[k] << 0.2, 4.0;
  }
  set_soft_weights(d, 10.0, 1.0);
  // one stage with only a linear (L1) penalty
  d.Zl_bx[3].setZero();
  d.Zu_bx[3].setZero();
  solve_and_check(d, 5, 3);
}

TEST(QpIpm, AllConstraintTypesLongHorizon) {
  using Dims = OcpQpDims<4, 2, 40, 2, 2>;
  auto d = random_ocp<Dims>(601u);
  random_general_rows(d, 602u);
  d.idxbx = {1, 2};
  d.soft_bx = {false, true};
  d.soft_g = {true, false};
  d.x0 << 1.0, 0.3, -0.2, 0.5;
  for (auto& l : d.lbu) l.setConstant(-0.4);
  for (auto& l : d.ubu) l.setConstant(0.4);
  for (std::size_t k = 0; k <= 40; ++k) {
    d.lbx[k] << -0.6, -0.1;
    d.ubx[k] << 0.6, 0.1;
    d.lg[k] << -0.3, -0.8;
    d.ug[k] << 0.3, 0.8;
  }
  set_soft_weights(d, 5.0, 0.5);
  solve_and_check(d, 10);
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

TEST(QpIpm, InvalidInputIsRejected) {
  using Dims = OcpQpDims<4, 2, 10, 2, 2>;
  auto base = random_ocp<Dims>(701u);
  random_general_rows(base, 702u);
  Solver<Dims> s;
  auto expect_invalid = [&](const OcpQpData<double, Dims>& d, const char* what) {
    EXPECT_EQ(s.solve(d, default_settings<double>()), QpStatus::InvalidInput) << what;
    EXPECT_EQ(s.sol->status, QpStatus::InvalidInput);
  };
  {
    auto d = base;
    d.A[3](1, 2) = kNaN;
    expect_invalid(d, "NaN in A");
  }
  {
    auto d = base;
    d.q[10](0) = kNaN;
    expect_invalid(d, "NaN in q_N");
  }
  {
    auto d = base;
    d.Q[2](0, 0) = test::kInf;
    expect_invalid(d, "Inf in Q");
  }
  {
    auto d = base;
    d.x0(1) = kNaN;
    expect_invalid(d, "NaN in x0");
  }
  {
    auto d = base;
    d.lbu[4](0) = kNaN;
    expect_invalid(d, "NaN bound");
  }
  {
    auto d = base;
    d.lbu[4](1) = 1.0;
    d.ubu[4](1) = 0.5;
    expect_invalid(d, "lbu > ubu");
  }
  {
    auto d = base;
    d.lbx[2](0) = 1.0;
    d.ubx[2](0) = -1.0;
    expect_invalid(d, "lbx > ubx on a hard row");
  }
  {
    auto d = base;
    d.lg[0](1) = test::kInf;
    expect_invalid(d, "lower bound +inf");
  }
  {
    auto d = base;
    d.idxbx[1] = 4;
    expect_invalid(d, "idxbx out of range");
  }
  {
    auto d = base;
    d.soft_g = {true, false};
    d.lg[5](0) = -1.0;
    d.Zl_g[5](0) = -1.0;
    expect_invalid(d, "negative soft weight");
  }
  // the solver is not stuck after rejected inputs
  EXPECT_EQ(s.solve(base, default_settings<double>()), QpStatus::Solved);
  // lb > ub on a soft row is a relaxable (valid) problem
  auto d = base;
  d.soft_bx = {true, false};
  set_soft_weights(d, 1.0, 1.0);
  d.lbx[2](0) = 1.0;
  d.ubx[2](0) = -1.0;
  EXPECT_EQ(s.solve(d, tight_settings()), QpStatus::Solved);
  EXPECT_LT(kkt_errors(d, *s.sol).max(), 1e-8);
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

TEST(QpIpm, OverflowingDataNeverReportsSuccess) {
  using Dims = OcpQpDims<4, 2, 10, 0, 0>;
  auto d = random_ocp<Dims>(801u);
  for (auto& l : d.lbu) l.setConstant(-1.0);
  for (auto& l : d.ubu) l.setConstant(1.0);
  d.Q[5] *= 1e300;
  d.A[2] *= 1e200;
  Solver<Dims> s;
  const QpStatus st = s.solve(d, default_settings<double>());
  if (st == QpStatus::Solved) {
    EXPECT_TRUE(all_finite(*s.sol));
  } else {
    EXPECT_TRUE(st == QpStatus::NonFinite || st == QpStatus::MinStep || st == QpStatus::MaxIterations ||
                st == QpStatus::Infeasible)
        << to_string(st);
  }
}

template <typename Dims>
OcpQpData<float, Dims> to_float(const OcpQpData<double, Dims>& d) {
  OcpQpData<float, Dims> f;
  for (std::size_t k = 0; k < d.A.size(); ++k) {
    f.A[k] = d.A[k].template cast<float>();
    f.B[k] = d.B[k].template cast<float>();
    f.b[k] = d.b[k].template cast<float>();
    f.S[k] = d.S[k].template cast<float>();
    f.R[k] = d.R[k].template cast<float>();
    f.r[k] = d.r[k].template cast<float>();
    f.lbu[k] = d.lbu[k].template cast<float>();
    f.ubu[k] = d.ubu[k].template cast<float>();
    f.D[k] = d.D[k].template cast<float>();
  }
  for (std::size_t k = 0; k < d.Q.size(); ++k) {
    f.Q[k] = d.Q[k].template cast<float>();
    f.q[k] = d.q[k].template cast<float>();
    f.lbx[k] = d.lbx[k].template cast<float>();
    f.ubx[k] = d.ubx[k].template cast<float>();
    f.C[k] = d.C[k].template cast<float>();
    f.lg[k] = d.lg[k].template cast<float>();
    f.ug[k] = d.ug[k].template cast<float>();
    f.Zl_bx[k] = d.Zl_bx[k].template cast<float>();
    f.Zu_bx[k] = d.Zu_bx[k].template cast<float>();
    f.zl_bx[k] = d.zl_bx[k].template cast<float>();
    f.zu_bx[k] = d.zu_bx[k].template cast<float>();
    f.Zl_g[k] = d.Zl_g[k].template cast<float>();
    f.Zu_g[k] = d.Zu_g[k].template cast<float>();
    f.zl_g[k] = d.zl_g[k].template cast<float>();
    f.zu_g[k] = d.zu_g[k].template cast<float>();
  }
  f.idxbx = d.idxbx;
  f.soft_bx = d.soft_bx;
  f.soft_g = d.soft_g;
  f.x0 = d.x0.template cast<float>();
  return f;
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
  ASSERT_EQ(ipm->solve(f, default_settings<float>(), *sol), QpStatus::Solved);
  double dev = 0.0;
  for (std::size_t k = 0; k < 20; ++k) {
    dev = std::max(dev, (sol->u[k].cast<double>() - ref.sol->u[k]).lpNorm<Eigen::Infinity>());
    dev = std::max(dev, (sol->x[k + 1].cast<double>() - ref.sol->x[k + 1]).lpNorm<Eigen::Infinity>());
  }
  std::printf("float: %d iterations, max deviation from double %.2e  res %.2e %.2e %.2e %.2e\n", sol->iterations, dev,
              double(sol->res_stationarity), double(sol->res_equality), double(sol->res_inequality),
              double(sol->res_complementarity));
  EXPECT_LT(dev, 1e-4);
  EXPECT_LT(std::fabs(double(sol->objective) - ref.sol->objective), 1e-5 * std::max(1.0, std::fabs(ref.sol->objective)));
  EXPECT_TRUE(sol->x.back().allFinite());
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

TEST(QpIpm, WarmStartFromNearbyRandomProblem) {
  using Dims = OcpQpDims<4, 2, 30, 2, 2>;
  auto d = random_ocp<Dims>(1001u);
  random_general_rows(d, 1002u);
  d.idxbx = {0, 1};
  d.soft_g = {true, true};
  set_soft_weights(d, 10.0, 1.0);
  d.x0 << 0.5, -0.3, 0.2, 0.1;
  for (auto& l : d.lbu) l.setConstant(-0.3);
  for (auto& l : d.ubu) l.setConstant(0.3);
  for (std::size_t k = 0; k <= 30; ++k) {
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

TEST(QpIpm, X0SensitivityMatchesFiniteDifferences) {
  using Dims = OcpQpDims<6, 2, 50, 2, 2>;
  constexpr std::size_t Ns = 50;
  auto d = random_ocp<Dims>(1101u);
  random_general_rows(d, 1102u);
  for (auto& l : d.lbu) l.setConstant(-1e2);
  for (auto& l : d.ubu) l.setConstant(1e2);
  for (std::size_t k = 0; k <= Ns; ++k) {
    d.lbx[k].setConstant(-1e2);
    d.ubx[k].setConstant(1e2);
    d.lg[k].setConstant(-1e2);
    d.ug[k].setConstant(1e2);
  }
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
  for (std::size_t k = 0; k < Ns; ++k) {
    const Eigen::Vector2d fd_u = (sp.sol->u[k] - sm.sol->u[k]) / (2 * eps);
    const Eigen::Matrix<double, 6, 1> fd_x = (sp.sol->x[k + 1] - sm.sol->x[k + 1]) / (2 * eps);
    err = std::max({err, (fd_u - du[k]).lpNorm<Eigen::Infinity>(), (fd_x - dx[k + 1]).lpNorm<Eigen::Infinity>()});
    scale = std::max({scale, fd_u.lpNorm<Eigen::Infinity>(), fd_x.lpNorm<Eigen::Infinity>()});
  }
  EXPECT_LT(err / scale, 1e-6);
  EXPECT_EQ(dx[0], dx0);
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
