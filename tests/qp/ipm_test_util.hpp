#pragma once
// Shared helpers of the IPM tests: solver holder, tight settings, the KKT + dense-IPM check.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "firmware/common/noinline.hpp"
#include "firmware/qp/ipm.hpp"
#include "firmware/qp/qp_dims.hpp"
#include "tests/qp/dense_reference.hpp"
#include "tests/qp/qp_test_instances.hpp"
#include "tests/qp/qp_test_problems.hpp"

namespace rocket::qp::test {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline OcpQpSettings<double> tight_settings() {
  auto s = default_settings<double>();
  s.tol_stationarity = s.tol_equality = s.tol_inequality = s.tol_complementarity = 1e-10;
  return s;
}

template <typename Dims>
struct Solver {
  std::unique_ptr<OcpQpIpm<double, Dims>> ipm = std::make_unique<OcpQpIpm<double, Dims>>();
  std::unique_ptr<OcpQpSolution<double, Dims>> sol = std::make_unique<OcpQpSolution<double, Dims>>();
  QpStatus solve(const OcpQpData<double, Dims>& d, const OcpQpSettings<double>& s) {
    return compiled_solve(*ipm, d, s, *sol);
  }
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

template <typename Dims>
ROCKET_NOINLINE OcpQpData<float, Dims> to_float(const OcpQpData<double, Dims>& d) {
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

}  // namespace rocket::qp::test
