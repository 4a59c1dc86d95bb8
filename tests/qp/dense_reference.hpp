#pragma once
// Dense reference methods for the QP-solver tests (dynamic Eigen, tests only):
//  - the OCP QP written as one dense QP in y = [u_0; x_1; u_1; x_2; ...; u_{N-1}; x_N; soft slacks],
//  - a dense KKT solve of its equality-constrained part,
//  - an independent dense primal-dual IPM (Mehrotra, dense LU of the reduced KKT matrix),
//  - a KKT-condition checker for an OcpQpSolution written directly from the OCP formulation.
// Implementation in dense_reference.cpp (library qp_test_reference).

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "firmware/common/noinline.hpp"
#include "firmware/qp/qp_data.hpp"
#include "firmware/qp/qp_solution.hpp"

namespace rocket::qp::test {

struct DenseQp {
  Eigen::MatrixXd H;    // n x n
  Eigen::VectorXd g;    // n
  Eigen::MatrixXd Aeq;  // meq x n   Aeq y = beq (dynamics)
  Eigen::VectorXd beq;
  Eigen::MatrixXd Gin;  // min x n   Gin y <= hin
  Eigen::VectorXd hin;
  int n_ocp = 0;        // number of OCP variables (before the slacks)
};

// The OCP QP with dynamic sizes (so the heavy reference code is compiled once, in
// dense_reference.cpp, not once per test size).
struct DynOcp {
  int nx = 0, nu = 0, N = 0, nbx = 0, ng = 0;
  std::vector<Eigen::MatrixXd> A, B, Q, S, R, C, D;
  std::vector<Eigen::VectorXd> b, q, r, lbu, ubu, lbx, ubx, lg, ug;
  std::vector<Eigen::VectorXd> Zl_bx, Zu_bx, zl_bx, zu_bx, Zl_g, Zu_g, zl_g, zu_g;
  std::vector<int> idxbx;
  std::vector<bool> soft_bx, soft_g;
  Eigen::VectorXd x0;
};
struct DynSol {
  int nx = 0, nu = 0, N = 0;
  std::vector<Eigen::VectorXd> x, u, pi, lam_lbu, lam_ubu, lam_lbx, lam_ubx, lam_lg, lam_ug, sl_bx, su_bx, sl_g, su_g;
};

// KKT conditions of the OCP formulation evaluated at an OcpQpSolution, each relative to the
// magnitude of the terms it is made of (inf-norms):
//   stationarity (u, x and soft slacks), primal feasibility (dynamics and inequality sides),
//   dual feasibility (lam >= 0, soft-slack multiplier zl + Zl s - lam >= 0, lam = 0 on absent sides),
//   complementarity (lam * (row - lb + s) and s * (zl + Zl s - lam)).
struct KktErrors {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
  int active = 0;  // number of sides with a multiplier > 1e-6 * scale
  int violated_soft = 0;  // soft sides with slack > 1e-6
  double max() const { return std::max({stationarity, primal, dual, complementarity}); }
};

DenseQp build_dense(const DynOcp& d);
// Solution of the equality-constrained part (inequalities ignored): [H Aeq'; Aeq 0].
Eigen::VectorXd dense_eq_solve(const DenseQp& qp, Eigen::VectorXd* pi_dense = nullptr);
// Dense primal-dual IPM (Mehrotra predictor-corrector); returns y. converged is set when the
// residuals fell below 1e-11 (relative to the data).
Eigen::VectorXd dense_ipm(const DenseQp& qp, bool* converged = nullptr, int* iterations = nullptr);
// Max relative deviation of the primal trajectories of a solution from a dense y.
double primal_deviation(const DynSol& s, const Eigen::VectorXd& y);
KktErrors kkt_errors(const DynOcp& d, const DynSol& s);

template <typename V>
std::vector<Eigen::MatrixXd> to_dyn_vec(const V& arr) {
  std::vector<Eigen::MatrixXd> out;
  for (const auto& m : arr) out.emplace_back(m);
  return out;
}
template <typename V>
std::vector<Eigen::VectorXd> to_dyn_vvec(const V& arr) {
  std::vector<Eigen::VectorXd> out;
  for (const auto& m : arr) out.emplace_back(m);
  return out;
}

template <typename Dims>
DynOcp to_dyn(const OcpQpData<double, Dims>& d) {
  DynOcp o;
  o.nx = Dims::nx;
  o.nu = Dims::nu;
  o.N = Dims::horizon;
  o.nbx = Dims::nbx;
  o.ng = Dims::ng;
  o.A = to_dyn_vec(d.A);
  o.B = to_dyn_vec(d.B);
  o.Q = to_dyn_vec(d.Q);
  o.S = to_dyn_vec(d.S);
  o.R = to_dyn_vec(d.R);
  o.C = to_dyn_vec(d.C);
  o.D = to_dyn_vec(d.D);
  o.b = to_dyn_vvec(d.b);
  o.q = to_dyn_vvec(d.q);
  o.r = to_dyn_vvec(d.r);
  o.lbu = to_dyn_vvec(d.lbu);
  o.ubu = to_dyn_vvec(d.ubu);
  o.lbx = to_dyn_vvec(d.lbx);
  o.ubx = to_dyn_vvec(d.ubx);
  o.lg = to_dyn_vvec(d.lg);
  o.ug = to_dyn_vvec(d.ug);
  o.Zl_bx = to_dyn_vvec(d.Zl_bx);
  o.Zu_bx = to_dyn_vvec(d.Zu_bx);
  o.zl_bx = to_dyn_vvec(d.zl_bx);
  o.zu_bx = to_dyn_vvec(d.zu_bx);
  o.Zl_g = to_dyn_vvec(d.Zl_g);
  o.Zu_g = to_dyn_vvec(d.Zu_g);
  o.zl_g = to_dyn_vvec(d.zl_g);
  o.zu_g = to_dyn_vvec(d.zu_g);
  o.idxbx.assign(d.idxbx.begin(), d.idxbx.end());
  o.soft_bx.assign(d.soft_bx.begin(), d.soft_bx.end());
  o.soft_g.assign(d.soft_g.begin(), d.soft_g.end());
  o.x0 = d.x0;
  return o;
}

template <typename Dims>
DynSol to_dyn(const OcpQpSolution<double, Dims>& s) {
  DynSol o;
  o.nx = Dims::nx;
  o.nu = Dims::nu;
  o.N = Dims::horizon;
  o.x = to_dyn_vvec(s.x);
  o.u = to_dyn_vvec(s.u);
  o.pi = to_dyn_vvec(s.pi);
  o.lam_lbu = to_dyn_vvec(s.lam_lbu);
  o.lam_ubu = to_dyn_vvec(s.lam_ubu);
  o.lam_lbx = to_dyn_vvec(s.lam_lbx);
  o.lam_ubx = to_dyn_vvec(s.lam_ubx);
  o.lam_lg = to_dyn_vvec(s.lam_lg);
  o.lam_ug = to_dyn_vvec(s.lam_ug);
  o.sl_bx = to_dyn_vvec(s.sl_bx);
  o.su_bx = to_dyn_vvec(s.su_bx);
  o.sl_g = to_dyn_vvec(s.sl_g);
  o.su_g = to_dyn_vvec(s.su_g);
  return o;
}

template <typename Dims>
DenseQp build_dense(const OcpQpData<double, Dims>& d) {
  return build_dense(to_dyn(d));
}
template <typename Dims>
double primal_deviation(const OcpQpSolution<double, Dims>& s, const Eigen::VectorXd& y) {
  return primal_deviation(to_dyn(s), y);
}
// noinline: an explicit instantiation declaration then keeps it out of the calling unit (condensing_test_util.hpp).
template <typename Dims>
ROCKET_NOINLINE KktErrors kkt_errors(const OcpQpData<double, Dims>& d, const OcpQpSolution<double, Dims>& s) {
  return kkt_errors(to_dyn(d), to_dyn(s));
}

}  // namespace rocket::qp::test
