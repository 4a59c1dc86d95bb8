#pragma once
// Full condensing of a stage-wise OCP QP into a dense QP in the inputs (docs/condensing.md), and
// a solver with OcpQpIpm's interface built on it (dense_ipm.hpp).
//
//   v = [u_0; ...; u_{N-1}]                                   NV = N nu
//   x_k = Gam_k v + c_k,  c_0 = x0, c_{k+1} = A_k c_k + b_k   (Gam_k: nx x NV, columns >= k nu zero)
//   H   = R-bar + Gam'Q-bar Gam (+ S terms), by the backward recursion
//         P_N = Q_N, P_k = Q_k + A_k'P_{k+1}A_k,  F_k = A_k'P_{k+1}B_k + S_k',
//         H_kk = R_k + B_k'P_{k+1}B_k,  H_ik = Gam_k(:, i)' F_k (i < k)
//   g_k = r_k + S_k c_k + B_k'p_{k+1},  p_N = Q_N c_N + q_N, p_k = Q_k c_k + q_k + A_k'p_{k+1}
//
// Rows of the dense QP: box rows = the input bounds (hard); general rows, NC = (N+1) NG + N NBX:
//   k*NG + i                  row i of stage k = 0..N:  C_k Gam_k v + D_k u_k, bounds minus C_k c_k
//   (N+1)*NG + (k-1)*NBX + i  state bound i of stage k = 1..N: Gam_k[idxbx_i] v, bounds minus c_k
// with soft flags and weights carried 1:1. Row of stage k uses only the first min(k+1, N) nu
// columns (len). Cost of condense(): O(N^2 nu (nx + ng + nbx) nu) for the rows, O(N^2 nx nu^2)
// for H. All storage is inside the objects (about 2.1 MB for the condenser + dense data at
// nx = 6, nu = 2, N = 100, NBX = 2, NG = 3, double): static storage, not the stack.

#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "firmware/common/noinline.hpp"
#include "firmware/qp/ocp_qp_objective.hpp"
#include "firmware/qp/qp_data.hpp"
#include "firmware/qp/qp_settings.hpp"
#include "firmware/qp/qp_solution.hpp"
#include "firmware/qp/qp_status.hpp"
#include "host_sim/qp_condensing/dense_ipm.hpp"
#include "host_sim/qp_condensing/partial_condensing.hpp"  // stage_adjoint

namespace rocket::qp {

template <typename T, typename Dims>
class FullCondenser {
 public:
  static constexpr int NX = Dims::nx, NU = Dims::nu, N = Dims::horizon, NBX = Dims::nbx, NG = Dims::ng;
  static constexpr int NV = N * NU;                        // dense variables
  static constexpr int NC = (N + 1) * NG + N * NBX;        // dense general rows
  static constexpr int OSB = (N + 1) * NG;                 // first state-bound row
  static constexpr std::size_t Ns = static_cast<std::size_t>(N);
  template <int R>
  using Vec = Eigen::Matrix<T, R, 1>;
  template <int R, int C>
  using Mat = Eigen::Matrix<T, R, C>;
  using Data = OcpQpData<T, Dims>;
  using Solution = OcpQpSolution<T, Dims>;
  using DenseData = DenseQpData<T, NV, NC>;
  using DenseSolution = DenseQpSolution<T, NV, NC>;

  // Returns false if idxbx is out of range (other invalid input carries over to dd).
  [[nodiscard]] ROCKET_NOINLINE bool condense(const Data& d, DenseData& dd) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(NBX); ++i)
      if (d.idxbx[i] < 0 || d.idxbx[i] >= NX) return false;
    forward(d);
    backward(d);
    auto H = dd.H();
    for (std::size_t k = 0; k < Ns; ++k) {
      const int ok = static_cast<int>(k) * NU;
      H.template block<NU, NU>(ok, ok).noalias() = d.R[k] + d.B[k].transpose() * P_[k + 1] * d.B[k];
      if (k > 0) {
        // H(0:k nu, block k) = Gam_k(:, 0:k nu)' F_k, and its transpose
        H.block(0, ok, ok, NU).noalias() = Gam_[k].leftCols(ok).transpose().lazyProduct(F_[k]);
        H.block(ok, 0, NU, ok) = H.block(0, ok, ok, NU).transpose();
      }
      dd.g.template segment<NU>(ok).noalias() = d.r[k] + d.S[k] * c_[k] + d.B[k].transpose() * p_[k + 1];
      dd.lbv.template segment<NU>(ok) = d.lbu[k];
      dd.ubv.template segment<NU>(ok) = d.ubu[k];
    }
    auto C = dd.C();
    for (std::size_t k = 0; k <= Ns; ++k) {
      const int ki = static_cast<int>(k);
      const int n = k < Ns ? (ki + 1) * NU : NV;  // nonzero columns of the stage-k general rows
      for (int i = 0; i < NG; ++i) {
        const int r = ki * NG + i;
        const std::size_t rs = static_cast<std::size_t>(r);
        C.row(r).head(n).noalias() = d.C[k].row(i).lazyProduct(Gam_[k].leftCols(n));
        if (k < Ns) C.row(r).template segment<NU>(ki * NU) += d.D[k].row(i);
        C.row(r).tail(NV - n).setZero();
        dd.len[rs] = n;
        const T off = d.C[k].row(i).dot(c_[k]);
        set_row(dd, r, d.lg[k](i), d.ug[k](i), off, d.soft_g[static_cast<std::size_t>(i)], d.Zl_g[k](i),
                d.Zu_g[k](i), d.zl_g[k](i), d.zu_g[k](i));
      }
      if (k == 0) continue;
      for (int i = 0; i < NBX; ++i) {
        const int r = OSB + (ki - 1) * NBX + i;
        const int ix = d.idxbx[static_cast<std::size_t>(i)];
        const int nb = ki * NU;
        C.row(r).head(nb) = Gam_[k].row(ix).head(nb);
        C.row(r).tail(NV - nb).setZero();
        dd.len[static_cast<std::size_t>(r)] = nb;
        set_row(dd, r, d.lbx[k](i), d.ubx[k](i), c_[k](ix), d.soft_bx[static_cast<std::size_t>(i)], d.Zl_bx[k](i),
                d.Zu_bx[k](i), d.zl_bx[k](i), d.zu_bx[k](i));
      }
    }
    return true;
  }

  // Dense solution -> stage solution: inputs, states by forward simulation from x0, row
  // multipliers and slacks 1:1, pi by the adjoint recursion (stationarity in x_N, ..., x_1),
  // objective from the stage data; iterations, residuals and status copied.
  ROCKET_NOINLINE void expand(const Data& d, const DenseSolution& ds, Solution& sol) const {
    sol.x[0] = d.x0;
    for (std::size_t k = 0; k <= Ns; ++k) {
      const int ki = static_cast<int>(k);
      if (k < Ns) {
        const int ok = ki * NU;
        sol.u[k] = ds.v.template segment<NU>(ok);
        sol.lam_lbu[k] = ds.lam_l.template segment<NU>(ok).matrix();
        sol.lam_ubu[k] = ds.lam_u.template segment<NU>(ok).matrix();
        sol.x[k + 1].noalias() = d.A[k] * sol.x[k] + d.B[k] * sol.u[k] + d.b[k];
      }
      if constexpr (NG > 0) {
        const int r = NV + ki * NG;
        sol.lam_lg[k] = ds.lam_l.template segment<NG>(r).matrix();
        sol.lam_ug[k] = ds.lam_u.template segment<NG>(r).matrix();
        sol.sl_g[k] = ds.s_l.template segment<NG>(r).matrix();
        sol.su_g[k] = ds.s_u.template segment<NG>(r).matrix();
      }
      if constexpr (NBX > 0) {
        if (k == 0) {
          sol.lam_lbx[0].setZero();
          sol.lam_ubx[0].setZero();
          sol.sl_bx[0].setZero();
          sol.su_bx[0].setZero();
        } else {
          const int r = NV + OSB + (ki - 1) * NBX;
          sol.lam_lbx[k] = ds.lam_l.template segment<NBX>(r).matrix();
          sol.lam_ubx[k] = ds.lam_u.template segment<NBX>(r).matrix();
          sol.sl_bx[k] = ds.s_l.template segment<NBX>(r).matrix();
          sol.su_bx[k] = ds.s_u.template segment<NBX>(r).matrix();
        }
      }
    }
    for (std::size_t k = Ns; k >= 1; --k) sol.pi[k - 1] = stage_adjoint(d, sol, k);  // the adjoint recursion
    sol.objective = ocp_qp_objective(d, sol);
    sol.iterations = ds.iterations;
    sol.res_stationarity = ds.res_stationarity;
    sol.res_equality = ds.res_equality;
    sol.res_inequality = ds.res_inequality;
    sol.res_complementarity = ds.res_complementarity;
    sol.status = ds.status;
  }

  // Stage solution -> dense point (warm start): v = stacked inputs, row multipliers / slacks 1:1.
  ROCKET_NOINLINE void condense_solution(const Solution& sol, DenseSolution& ds) const {
    ds.set_zero();
    for (std::size_t k = 0; k <= Ns; ++k) {
      const int ki = static_cast<int>(k);
      if (k < Ns) {
        const int ok = ki * NU;
        ds.v.template segment<NU>(ok) = sol.u[k];
        ds.lam_l.template segment<NU>(ok) = sol.lam_lbu[k].array();
        ds.lam_u.template segment<NU>(ok) = sol.lam_ubu[k].array();
      }
      if constexpr (NG > 0) {
        const int r = NV + ki * NG;
        ds.lam_l.template segment<NG>(r) = sol.lam_lg[k].array();
        ds.lam_u.template segment<NG>(r) = sol.lam_ug[k].array();
        ds.s_l.template segment<NG>(r) = sol.sl_g[k].array();
        ds.s_u.template segment<NG>(r) = sol.su_g[k].array();
      }
      if constexpr (NBX > 0) {
        if (k == 0) continue;
        const int r = NV + OSB + (ki - 1) * NBX;
        ds.lam_l.template segment<NBX>(r) = sol.lam_lbx[k].array();
        ds.lam_u.template segment<NBX>(r) = sol.lam_ubx[k].array();
        ds.s_l.template segment<NBX>(r) = sol.sl_bx[k].array();
        ds.s_u.template segment<NBX>(r) = sol.su_bx[k].array();
      }
    }
  }

 private:
  std::array<Mat<NX, NV>, Ns + 1> Gam_;  // nx x NV state response to v (columns >= k nu zero)
  std::array<Vec<NX>, Ns + 1> c_;        // nx free response from x0
  std::array<Mat<NX, NX>, Ns + 1> P_;    // nx x nx
  std::array<Vec<NX>, Ns + 1> p_;        // nx
  std::array<Mat<NX, NU>, Ns> F_;        // nx x nu

  static T shift_bound(T bound, T offset) {
    return std::fabs(bound) >= kBoundInfinity<T> || std::isnan(bound) ? bound : bound - offset;
  }
  static void set_row(DenseData& dd, int r, T lo, T hi, T off, bool soft, T Zl, T Zu, T zl, T zu) {
    dd.lc(r) = shift_bound(lo, off);
    dd.uc(r) = shift_bound(hi, off);
    dd.soft[static_cast<std::size_t>(r)] = soft;
    dd.Zl(r) = Zl;
    dd.Zu(r) = Zu;
    dd.zl(r) = zl;
    dd.zu(r) = zu;
  }

  ROCKET_QP_NOINLINE void forward(const Data& d) {
    Gam_[0].setZero();
    c_[0] = d.x0;
    for (std::size_t k = 0; k < Ns; ++k) {
      const int ok = static_cast<int>(k) * NU;
      Gam_[k + 1].setZero();
      if (k > 0) Gam_[k + 1].leftCols(ok).noalias() = d.A[k].lazyProduct(Gam_[k].leftCols(ok));
      Gam_[k + 1].template middleCols<NU>(ok) = d.B[k];
      c_[k + 1].noalias() = d.A[k] * c_[k] + d.b[k];
    }
  }

  ROCKET_QP_NOINLINE void backward(const Data& d) {
    P_[Ns] = d.Q[Ns];
    p_[Ns].noalias() = d.Q[Ns] * c_[Ns] + d.q[Ns];
    for (std::size_t k = Ns; k-- > 0;) {
      const Mat<NX, NX> AtP = d.A[k].transpose() * P_[k + 1];
      F_[k].noalias() = AtP * d.B[k];
      F_[k] += d.S[k].transpose();
      P_[k].noalias() = AtP * d.A[k];
      P_[k] += d.Q[k];
      p_[k].noalias() = d.Q[k] * c_[k] + d.A[k].transpose() * p_[k + 1];
      p_[k] += d.q[k];
    }
  }
};

// DenseQpIpm on the fully condensed QP, with the interface of OcpQpIpm::solve. Warm start: the
// incoming stage solution is condensed (condense_solution). About 2.7 MB at the landing size
// (N = 100): static storage only.
template <typename T, typename Dims>
class FullCondensingQpSolver {
 public:
  using Condenser = FullCondenser<T, Dims>;
  using Data = OcpQpData<T, Dims>;
  using Settings = OcpQpSettings<T>;
  using Solution = OcpQpSolution<T, Dims>;
  static constexpr int NV = Condenser::NV, NC = Condenser::NC;

  [[nodiscard]] ROCKET_NOINLINE QpStatus solve(const Data& d, const Settings& s, Solution& sol) {
    sol.iterations = 0;
    if (!condenser_.condense(d, ddata_)) {
      sol.status = QpStatus::InvalidInput;
      return sol.status;
    }
    if (s.warm_start) condenser_.condense_solution(sol, dsol_);
    const QpStatus st = ipm_.solve(ddata_, s, dsol_);
    if (st == QpStatus::InvalidInput) {
      sol.status = st;
      return st;
    }
    condenser_.expand(d, dsol_, sol);
    return st;
  }

  const DenseQpData<T, NV, NC>& dense_data() const { return ddata_; }
  const DenseQpSolution<T, NV, NC>& dense_solution() const { return dsol_; }

 private:
  Condenser condenser_;
  DenseQpData<T, NV, NC> ddata_;
  DenseQpSolution<T, NV, NC> dsol_;
  DenseQpIpm<T, NV, NC> ipm_;
};

}  // namespace rocket::qp
