#pragma once
// KKT residual of the nonlinear OCP at a primal point (x, u) with the multipliers of a QP solution.
// The QP built at (x, u) has the NLP's gradients and constraint Jacobians there, so evaluating its
// optimality conditions at d = 0 gives the NLP's (multiplier signs as in qp_solution.hpp):
//   stationarity   grad f + J' multipliers, relative to max(1, largest |term| of that sum) (a sum of
//                  large terms that cancel is only known to the precision of its terms)
//   equality       max |F(x_k, u_k) - x_{k+1}|, relative to max(1, |x|)
//   inequality     largest violation of a side its slack does not take (soft_side_test_slack)
//   complementarity largest |lambda * gap| and slack sign condition, relative to max(1, |grad f|, |lambda|)

#include <cmath>

#include "firmware/qp/qp_data.hpp"
#include "firmware/qp/qp_solution.hpp"

namespace rocket::mpc {

template <typename T>
struct KktResidual {
  T stationarity = T(0);
  T equality = T(0);
  T inequality = T(0);
  T complementarity = T(0);
  T max() const { return std::fmax(std::fmax(stationarity, equality), std::fmax(inequality, complementarity)); }
};

// The slack a KKT test gives a soft side "value >= bound" violated by v >= 0 at a given primal point, with
// multiplier lam and penalty weights l1 (linear), l2 (quadratic). Taken up by the slack (s = v, its bound
// multiplier z + Z v - lam, complementarity (z + Z v - lam) v) or left as a violation of the side (s = 0,
// violation v): s = v iff z + Z v - lam <= 1, the cheaper of the two in Ipopt's measure (complementarity
// against violation). A side at the kink of its exact penalty (0 <= lam < z) violated at round-off (a plan
// pressed against the ground floor) has z + Z v - lam ~ z = 1e6: as a slack it would cost 1e6 v, as a
// violation v (and, in the SQP's test, lam v). Both solvers' tests read this rule.
template <typename T>
T soft_side_test_slack(T violation, T lam, T l1, T l2) {
  return l1 + l2 * violation - lam <= T(1) ? violation : T(0);
}

namespace detail {

// One inequality side "value >= bound" (lower) with multiplier lam; soft sides have slack weights.
template <typename T>
void side_residual(T gap, T lam, bool soft, T z, T Z, T& max_viol, T& max_comp, T& max_lam) {
  // gap = value - bound (lower) or bound - value (upper); absent sides have gap = +inf and lam = 0.
  if (!std::isfinite(gap)) return;
  max_lam = std::fmax(max_lam, std::fabs(lam));
  max_comp = std::fmax(max_comp, std::fmax(T(0), -lam));  // dual feasibility lam >= 0
  if (soft) {
    const T violation = std::fmax(T(0), -gap);
    const T s = soft_side_test_slack(violation, lam, z, Z);  // the slack for this primal point
    max_viol = std::fmax(max_viol, violation - s);            // what the slack leaves
    // d/ds: z + Z s - lam - nu = 0 with nu >= 0, nu s = 0
    const T nu = z + Z * s - lam;
    max_comp = std::fmax(max_comp, std::fmax(std::fmax(T(0), -nu), std::fabs(nu * s)));
    max_comp = std::fmax(max_comp, std::fabs(lam * (gap + s)));
  } else {
    max_viol = std::fmax(max_viol, std::fmax(T(0), -gap));
    max_comp = std::fmax(max_comp, std::fabs(lam * gap));
  }
}

}  // namespace detail

template <typename T, typename Dims, typename XArray, typename UArray, typename DefectArray>
KktResidual<T> ocp_kkt_residual(const qp::OcpQpData<T, typename Dims::Qp>& d, const XArray& x, const UArray& u,
                                const DefectArray& defects,
                                const qp::OcpQpSolution<T, typename Dims::Qp>& m) {
  constexpr int N = Dims::horizon, NX = Dims::nx, NU = Dims::nu, NG = Dims::ng;
  KktResidual<T> r;
  T grad_scale = T(1), term_scale = T(1), x_scale = T(1), max_viol = T(0), max_comp = T(0), max_lam = T(1), max_stat = T(0);
  for (int k = 0; k <= N; ++k) {
    const auto sk = static_cast<std::size_t>(k);
    x_scale = std::fmax(x_scale, x[sk].cwiseAbs().maxCoeff());
    // gradient of the Lagrangian with respect to x_k (k >= 1) and u_k (k < N)
    Eigen::Matrix<T, NX, 1> gx = d.Q[sk] * x[sk] + d.q[sk];
    if (k < N) gx += d.S[sk].transpose() * u[sk];
    grad_scale = std::fmax(grad_scale, gx.cwiseAbs().maxCoeff());
    if (k < N) {
      const Eigen::Matrix<T, NX, 1> Api = d.A[sk].transpose() * m.pi[sk];
      term_scale = std::fmax(term_scale, Api.cwiseAbs().maxCoeff());
      gx += Api;
    }
    if (k > 0) {
      term_scale = std::fmax(term_scale, m.pi[sk - 1].cwiseAbs().maxCoeff());
      gx -= m.pi[sk - 1];
    }
    if (k > 0) {
      for (int i = 0; i < Dims::nbx; ++i) {
        const auto si = static_cast<std::size_t>(i);
        const int idx = d.idxbx[si];
        gx[idx] -= m.lam_lbx[sk][i] - m.lam_ubx[sk][i];
        const T xi = x[sk][idx];
        detail::side_residual(xi - d.lbx[sk][i], m.lam_lbx[sk][i], d.soft_bx[si], d.zl_bx[sk][i], d.Zl_bx[sk][i],
                              max_viol, max_comp, max_lam);
        detail::side_residual(d.ubx[sk][i] - xi, m.lam_ubx[sk][i], d.soft_bx[si], d.zu_bx[sk][i], d.Zu_bx[sk][i],
                              max_viol, max_comp, max_lam);
      }
    }
    Eigen::Matrix<T, NU, 1> gu = Eigen::Matrix<T, NU, 1>::Zero();
    if (k < N) {
      gu = d.R[sk] * u[sk] + d.S[sk] * x[sk] + d.r[sk];
      grad_scale = std::fmax(grad_scale, gu.cwiseAbs().maxCoeff());
      const Eigen::Matrix<T, NU, 1> Bpi = d.B[sk].transpose() * m.pi[sk];
      term_scale = std::fmax(term_scale, Bpi.cwiseAbs().maxCoeff());
      term_scale = std::fmax(term_scale, (m.lam_lbu[sk] - m.lam_ubu[sk]).cwiseAbs().maxCoeff());
      gu += Bpi - (m.lam_lbu[sk] - m.lam_ubu[sk]);
      for (int i = 0; i < NU; ++i) {
        detail::side_residual(u[sk][i] - d.lbu[sk][i], m.lam_lbu[sk][i], false, T(0), T(0), max_viol, max_comp,
                              max_lam);
        detail::side_residual(d.ubu[sk][i] - u[sk][i], m.lam_ubu[sk][i], false, T(0), T(0), max_viol, max_comp,
                              max_lam);
      }
    }
    if constexpr (NG > 0) {
      if (k > 0) {
        Eigen::Matrix<T, NG, 1> row = d.C[sk] * x[sk];
        if (k < N) row += d.D[sk] * u[sk];
        const Eigen::Matrix<T, NG, 1> net = m.lam_lg[sk] - m.lam_ug[sk];
        gx -= d.C[sk].transpose() * net;
        if (k < N) gu -= d.D[sk].transpose() * net;
        for (int i = 0; i < NG; ++i) {
          const auto si = static_cast<std::size_t>(i);
          detail::side_residual(row[i] - d.lg[sk][i], m.lam_lg[sk][i], d.soft_g[si], d.zl_g[sk][i], d.Zl_g[sk][i],
                                max_viol, max_comp, max_lam);
          detail::side_residual(d.ug[sk][i] - row[i], m.lam_ug[sk][i], d.soft_g[si], d.zu_g[sk][i], d.Zu_g[sk][i],
                                max_viol, max_comp, max_lam);
        }
      }
    }
    if (k > 0) max_stat = std::fmax(max_stat, gx.cwiseAbs().maxCoeff());
    if (k < N) max_stat = std::fmax(max_stat, gu.cwiseAbs().maxCoeff());
  }
  T max_defect = T(0);
  for (int k = 0; k < N; ++k) max_defect = std::fmax(max_defect, defects[static_cast<std::size_t>(k)].cwiseAbs().maxCoeff());
  r.stationarity = max_stat / std::fmax(grad_scale, term_scale);
  r.equality = max_defect / x_scale;
  r.inequality = max_viol / x_scale;
  r.complementarity = max_comp / std::fmax(grad_scale, max_lam);
  return r;
}

}  // namespace rocket::mpc
