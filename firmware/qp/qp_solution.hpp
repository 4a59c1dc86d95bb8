#pragma once
// Primal-dual solution of an OcpQpData problem; also the warm start of the next solve.
//
// Sign conventions (all inequality multipliers >= 0):
//   L = f(x,u,s) + sum_k pi_k'(A_k x_k + B_k u_k + b_k - x_{k+1})
//       - lam_l'(row - lb + s_l) - lam_u'(ub - row + s_u)
// so at the optimum  R u + S x + r + B'pi_k - (lam_lbu - lam_ubu) - D'(lam_lg - lam_ug) = 0  etc.

#include <array>

#include <Eigen/Core>

#include "firmware/qp/qp_status.hpp"

namespace rocket::qp {

template <typename T, typename Dims>
struct OcpQpSolution {
  static constexpr int NX = Dims::nx, NU = Dims::nu, N = Dims::horizon, NBX = Dims::nbx,
                       NG = Dims::ng;
  static constexpr std::size_t Ns = static_cast<std::size_t>(N);
  template <int R>
  using Vec = Eigen::Matrix<T, R, 1>;

  std::array<Vec<NX>, Ns + 1> x;   // states, x[0] = x0
  std::array<Vec<NU>, Ns> u;       // inputs
  std::array<Vec<NX>, Ns> pi;      // dynamics multipliers (of x_{k+1} = A x_k + B u_k + b_k)

  std::array<Vec<NU>, Ns> lam_lbu, lam_ubu;       // input-bound multipliers
  std::array<Vec<NBX>, Ns + 1> lam_lbx, lam_ubx;  // state-bound multipliers (entry 0 is zero)
  std::array<Vec<NG>, Ns + 1> lam_lg, lam_ug;     // general-constraint multipliers
  std::array<Vec<NBX>, Ns + 1> sl_bx, su_bx;      // slacks of soft state bounds (0 on hard rows)
  std::array<Vec<NG>, Ns + 1> sl_g, su_g;         // slacks of soft general rows (0 on hard rows)

  T objective = T(0);         // QP objective incl. slack penalties and the constant x_0 terms
  int iterations = 0;         // IPM iterations of the last solve
  T res_stationarity = T(0);  // scaled inf-norm residuals at return (docs/qp-solver.md)
  T res_equality = T(0);
  T res_inequality = T(0);
  T res_complementarity = T(0);
  QpStatus status = QpStatus::InvalidInput;  // status of the solve that produced this

  OcpQpSolution() { set_zero(); }

  void set_zero() {
    for (std::size_t k = 0; k <= Ns; ++k) {
      x[k].setZero();
      lam_lbx[k].setZero();
      lam_ubx[k].setZero();
      lam_lg[k].setZero();
      lam_ug[k].setZero();
      sl_bx[k].setZero();
      su_bx[k].setZero();
      sl_g[k].setZero();
      su_g[k].setZero();
    }
    for (std::size_t k = 0; k < Ns; ++k) {
      u[k].setZero();
      pi[k].setZero();
      lam_lbu[k].setZero();
      lam_ubu[k].setZero();
    }
  }

  // Shift by one stage for a receding-horizon warm start: entry k takes entry k+1, the last entry
  // is kept. (x[0] is overwritten by the new x0 in the next solve.)
  void shift() {
    for (std::size_t k = 0; k < Ns; ++k) {
      x[k] = x[k + 1];
      lam_lbx[k] = lam_lbx[k + 1];
      lam_ubx[k] = lam_ubx[k + 1];
      lam_lg[k] = lam_lg[k + 1];
      lam_ug[k] = lam_ug[k + 1];
      sl_bx[k] = sl_bx[k + 1];
      su_bx[k] = su_bx[k + 1];
      sl_g[k] = sl_g[k + 1];
      su_g[k] = su_g[k + 1];
    }
    for (std::size_t k = 0; k + 1 < Ns; ++k) {
      u[k] = u[k + 1];
      pi[k] = pi[k + 1];
      lam_lbu[k] = lam_lbu[k + 1];
      lam_ubu[k] = lam_ubu[k + 1];
    }
  }
};

}  // namespace rocket::qp
