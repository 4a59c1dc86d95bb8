#pragma once
// The objective of an OcpQpData problem (qp_data.hpp) at a point: the one definition, used by the IPM
// (the objective it reports), the host condensers (the expanded solution's objective) and the SQP (its
// QP model at the iterate, the soft part of its NLP objective).
//
//   f(x, u, s) = sum_{k<N} [0.5 x_k'Q_k x_k + q_k'x_k + 0.5 u_k'R_k u_k + r_k'u_k + u_k'S_k x_k]
//                + 0.5 x_N'Q_N x_N + q_N'x_N                    (constant x_0 terms included)
//                + sum over the present sides of soft rows of z s + 0.5 Z s^2
//
// Soft rows: state bounds at k = 1..N (x_0 bounds are ignored), general rows at k = 0..N. The slacks s
// are either a solution's (sl_bx, su_bx, sl_g, su_g) or the optimal ones at (x, u), s = max(0, violation).
// No heap; the sums run stage by stage in a fixed order (cost first, then the penalties).

#include <cstddef>

#include <Eigen/Core>

#include "firmware/qp/qp_data.hpp"
#include "firmware/qp/qp_solution.hpp"

namespace rocket::qp {

// Penalty z s + 0.5 Z s^2 of one soft side with slack s >= 0.
template <typename T>
T slack_penalty(T s, T l1, T l2) {
  return s * (l1 + T(0.5) * l2 * s);
}

// The quadratic cost 0.5 z'Hz + g'z at (x, u) (x: N+1 states of nx, u: N inputs of nu), no penalties.
template <typename T, typename Dims, typename XArray, typename UArray>
T ocp_qp_cost(const OcpQpData<T, Dims>& d, const XArray& x, const UArray& u) {
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  T J = T(0);
  for (std::size_t k = 0; k <= Ns; ++k) {
    J += T(0.5) * x[k].dot(d.Q[k] * x[k]) + d.q[k].dot(x[k]);
    if (k < Ns) J += T(0.5) * u[k].dot(d.R[k] * u[k]) + d.r[k].dot(u[k]) + u[k].dot(d.S[k] * x[k]);
  }
  return J;
}

// The penalties with the slacks of a solution.
template <typename T, typename Dims>
T ocp_qp_slack_penalties(const OcpQpData<T, Dims>& d, const OcpQpSolution<T, Dims>& sol) {
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  T J = T(0);
  for (std::size_t k = 0; k <= Ns; ++k) {
    for (int i = 0; i < Dims::nbx && k > 0; ++i) {
      if (!d.soft_bx[static_cast<std::size_t>(i)]) continue;
      if (d.lbx[k][i] > -kBoundInfinity<T>) J += slack_penalty(sol.sl_bx[k][i], d.zl_bx[k][i], d.Zl_bx[k][i]);
      if (d.ubx[k][i] < kBoundInfinity<T>) J += slack_penalty(sol.su_bx[k][i], d.zu_bx[k][i], d.Zu_bx[k][i]);
    }
    for (int i = 0; i < Dims::ng; ++i) {
      if (!d.soft_g[static_cast<std::size_t>(i)]) continue;
      if (d.lg[k][i] > -kBoundInfinity<T>) J += slack_penalty(sol.sl_g[k][i], d.zl_g[k][i], d.Zl_g[k][i]);
      if (d.ug[k][i] < kBoundInfinity<T>) J += slack_penalty(sol.su_g[k][i], d.zu_g[k][i], d.Zu_g[k][i]);
    }
  }
  return J;
}

// The penalties with the optimal slacks at (x, u): s = max(0, violation) on each present soft side (but
// those of general row skip_row, if >= 0).
template <typename T, typename Dims, typename XArray, typename UArray>
T ocp_qp_optimal_slack_penalties(const OcpQpData<T, Dims>& d, const XArray& x, const UArray& u, int skip_row = -1) {
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  auto side = [](T violation, T l1, T l2) { return violation > T(0) ? slack_penalty(violation, l1, l2) : T(0); };
  T J = T(0);
  for (std::size_t k = 0; k <= Ns; ++k) {
    for (int i = 0; i < Dims::nbx && k > 0; ++i) {
      if (!d.soft_bx[static_cast<std::size_t>(i)]) continue;
      const T xi = x[k][d.idxbx[static_cast<std::size_t>(i)]];
      if (d.lbx[k][i] > -kBoundInfinity<T>) J += side(d.lbx[k][i] - xi, d.zl_bx[k][i], d.Zl_bx[k][i]);
      if (d.ubx[k][i] < kBoundInfinity<T>) J += side(xi - d.ubx[k][i], d.zu_bx[k][i], d.Zu_bx[k][i]);
    }
    if constexpr (Dims::ng > 0) {
      Eigen::Matrix<T, Dims::ng, 1> row = d.C[k] * x[k];  // C x + D u (ng)
      if (k < Ns) row += d.D[k] * u[k];
      for (int i = 0; i < Dims::ng; ++i) {
        if (!d.soft_g[static_cast<std::size_t>(i)] || i == skip_row) continue;
        if (d.lg[k][i] > -kBoundInfinity<T>) J += side(d.lg[k][i] - row[i], d.zl_g[k][i], d.Zl_g[k][i]);
        if (d.ug[k][i] < kBoundInfinity<T>) J += side(row[i] - d.ug[k][i], d.zu_g[k][i], d.Zu_g[k][i]);
      }
    }
  }
  return J;
}

// f at a solution (its x, u and slacks); the objective OcpQpIpm and the condensing solvers report.
template <typename T, typename Dims>
T ocp_qp_objective(const OcpQpData<T, Dims>& d, const OcpQpSolution<T, Dims>& sol) {
  return ocp_qp_cost(d, sol.x, sol.u) + ocp_qp_slack_penalties(d, sol);
}

// f at (x, u) with the optimal slacks (x_0 = x[0] as given, not d.x0).
template <typename T, typename Dims, typename XArray, typename UArray>
T ocp_qp_objective(const OcpQpData<T, Dims>& d, const XArray& x, const UArray& u) {
  return ocp_qp_cost(d, x, u) + ocp_qp_optimal_slack_penalties(d, x, u);
}

}  // namespace rocket::qp
