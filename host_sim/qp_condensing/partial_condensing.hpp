#pragma once
// Partial condensing of a stage-wise OCP QP (docs/condensing.md).
//
// NB consecutive stages k = K*NB + j (j = 0..NB-1) are merged into one block stage K of a QP of
// the same form (OcpQpData) with horizon N/NB:
//
//   block state   X_K = x_{K*NB}                          nx        (X_0 = x0)
//   block input   U_K = [u_{K*NB}; ...; u_{K*NB+NB-1}]    nu*NB
//   in-block      x_{K*NB+j} = Phi_j X_K + Gam_j U_K + c_j          (Phi_0 = I, Gam_0 = 0, c_0 = 0)
//   dynamics      X_{K+1} = Phi_NB X_K + Gam_NB U_K + c_NB
//
// Rows of block stage K < N/NB (NGB = NB*NG + (NB-1)*NBX general rows):
//   input bounds  the NB stage input bounds, stacked (hard, 1:1)
//   state bounds  x_{K*NB}[idxbx] (the block's first state; ignored at K = 0 as in the stage QP)
//   general rows  j*NG + i             : row i of stage j (C_j x_j + D_j u_j, bounds minus C_j c_j)
//                 NB*NG + (j-1)*NBX + i : state bound i of in-block stage j = 1..NB-1
//                                        (bounds minus c_j[idxbx_i])
// Terminal block stage N/NB: Q_N, q_N, the state bounds of x_N and rows 0..NG-1 = C_N; the other
// general rows are absent. Soft flags and the per-row weights Zl, Zu, zl, zu carry over 1:1 (a
// soft stage row stays a soft block row with the same penalty), so the block QP has exactly the
// same solution set. Constant cost terms are dropped (the expanded solution's objective is
// recomputed from the stage data).
//
// Cost of condense(): O(N (NB (nu NB) nx (nx + ng) + nx^3)) flops (block Hessian by a backward
// Lyapunov-type recursion, O(NB^2) nu x nu blocks per block). All storage is fixed size and lives
// in the object; no heap.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "firmware/common/noinline.hpp"
#include "firmware/qp/ipm.hpp"
#include "firmware/qp/ocp_qp_objective.hpp"
#include "firmware/qp/qp_data.hpp"
#include "firmware/qp/qp_dims.hpp"
#include "firmware/qp/qp_settings.hpp"
#include "firmware/qp/qp_solution.hpp"
#include "firmware/qp/qp_status.hpp"

namespace rocket::qp {

// Sizes of the NB-block QP of a stage QP with sizes Dims.
template <typename Dims, int NB>
struct PartialCondensedDims {
  static_assert(NB >= 1, "block size must be positive");
  static_assert(Dims::horizon % NB == 0, "the horizon must be a multiple of the block size");
  static constexpr int ng_block = NB * Dims::ng + (NB - 1) * Dims::nbx;  // general rows per block
  using type = OcpQpDims<Dims::nx, Dims::nu * NB, Dims::horizon / NB, Dims::nbx, ng_block>;
};

// The dynamics multiplier pi_{k-1} (nx) of a stage solution from its stationarity in x_k, k = 1..N (the
// adjoint recursion of both condensers' expansion; the u_k and pi_k terms only for k < N):
//   pi_{k-1} = Q_k x_k + q_k + S_k'u_k + A_k'pi_k - C_k'(lam_lg - lam_ug) - J'(lam_lbx - lam_ubx)
template <typename T, typename Dims>
Eigen::Matrix<T, Dims::nx, 1> stage_adjoint(const OcpQpData<T, Dims>& d, const OcpQpSolution<T, Dims>& sol,
                                            std::size_t k) {
  constexpr int NBX = Dims::nbx, NG = Dims::ng;
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  Eigen::Matrix<T, Dims::nx, 1> g = d.Q[k] * sol.x[k] + d.q[k];
  if (k < Ns) g.noalias() += d.S[k].transpose() * sol.u[k] + d.A[k].transpose() * sol.pi[k];
  if constexpr (NG > 0) g.noalias() -= d.C[k].transpose() * (sol.lam_lg[k] - sol.lam_ug[k]);
  for (int i = 0; i < NBX; ++i) g(d.idxbx[static_cast<std::size_t>(i)]) -= sol.lam_lbx[k](i) - sol.lam_ubx[k](i);
  return g;
}

template <typename T, typename Dims, int NB>
class PartialCondenser {
 public:
  using BlockDims = typename PartialCondensedDims<Dims, NB>::type;
  static constexpr int NX = Dims::nx, NU = Dims::nu, N = Dims::horizon, NBX = Dims::nbx, NG = Dims::ng;
  static constexpr int NUB = NU * NB;         // block input size
  static constexpr int NBLK = N / NB;         // block horizon
  static constexpr int NGB = BlockDims::ng;   // block general rows
  static constexpr int OSB = NB * NG;         // first in-block state-bound row among the general rows
  static constexpr std::size_t Ns = static_cast<std::size_t>(N);
  static constexpr std::size_t Nbs = static_cast<std::size_t>(NBLK);
  static constexpr std::size_t NBs = static_cast<std::size_t>(NB);
  template <int R>
  using Vec = Eigen::Matrix<T, R, 1>;
  template <int R, int C>
  using Mat = Eigen::Matrix<T, R, C>;
  using Data = OcpQpData<T, Dims>;
  using Solution = OcpQpSolution<T, Dims>;
  using BlockData = OcpQpData<T, BlockDims>;
  using BlockSolution = OcpQpSolution<T, BlockDims>;

  // Stage QP -> block QP. Returns false (bd unspecified) if idxbx is out of range; every other
  // invalid input (NaN, lb > ub on hard rows, bad weights) carries over to bd and is reported by
  // the block solver.
  [[nodiscard]] ROCKET_NOINLINE bool condense(const Data& d, BlockData& bd) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(NBX); ++i)
      if (d.idxbx[i] < 0 || d.idxbx[i] >= NX) return false;
    bd.idxbx = d.idxbx;
    bd.soft_bx = d.soft_bx;
    for (std::size_t j = 0; j < NBs; ++j)
      for (std::size_t i = 0; i < static_cast<std::size_t>(NG); ++i)
        bd.soft_g[j * static_cast<std::size_t>(NG) + i] = d.soft_g[i];
    for (std::size_t j = 1; j < NBs; ++j)
      for (std::size_t i = 0; i < static_cast<std::size_t>(NBX); ++i)
        bd.soft_g[static_cast<std::size_t>(OSB) + (j - 1) * static_cast<std::size_t>(NBX) + i] = d.soft_bx[i];
    bd.x0 = d.x0;
    for (std::size_t K = 0; K < Nbs; ++K) condense_block(d, K, bd);
    terminal_stage(d, bd);
    return true;
  }

  // Block solution -> stage solution: inputs, states (in-block states by forward simulation from
  // the block state), slacks and row multipliers (1:1), pi at block ends (1:1) and inside blocks
  // from the adjoint (stationarity in x_k) recursion, objective from the stage data. Iterations,
  // residuals (those of the block QP) and status are copied.
  ROCKET_NOINLINE void expand(const Data& d, const BlockSolution& bs, Solution& sol) const {
    for (std::size_t K = 0; K < Nbs; ++K) {
      const std::size_t k0 = K * NBs;
      sol.x[k0] = K == 0 ? d.x0 : bs.x[K];
      for (std::size_t j = 0; j < NBs; ++j) {
        const std::size_t k = k0 + j;
        const int oj = static_cast<int>(j) * NU;
        sol.u[k] = bs.u[K].template segment<NU>(oj);
        sol.lam_lbu[k] = bs.lam_lbu[K].template segment<NU>(oj);
        sol.lam_ubu[k] = bs.lam_ubu[K].template segment<NU>(oj);
        if (j + 1 < NBs) sol.x[k + 1].noalias() = d.A[k] * sol.x[k] + d.B[k] * sol.u[k] + d.b[k];
        if constexpr (NG > 0) {
          const int og = static_cast<int>(j) * NG;
          sol.lam_lg[k] = bs.lam_lg[K].template segment<NG>(og);
          sol.lam_ug[k] = bs.lam_ug[K].template segment<NG>(og);
          sol.sl_g[k] = bs.sl_g[K].template segment<NG>(og);
          sol.su_g[k] = bs.su_g[K].template segment<NG>(og);
        }
        if constexpr (NBX > 0) {
          if (j == 0) {
            sol.lam_lbx[k] = bs.lam_lbx[K];
            sol.lam_ubx[k] = bs.lam_ubx[K];
            sol.sl_bx[k] = bs.sl_bx[K];
            sol.su_bx[k] = bs.su_bx[K];
          } else {
            const int ob = OSB + (static_cast<int>(j) - 1) * NBX;
            sol.lam_lbx[k] = bs.lam_lg[K].template segment<NBX>(ob);
            sol.lam_ubx[k] = bs.lam_ug[K].template segment<NBX>(ob);
            sol.sl_bx[k] = bs.sl_g[K].template segment<NBX>(ob);
            sol.su_bx[k] = bs.su_g[K].template segment<NBX>(ob);
          }
        }
      }
      // adjoints: pi_{k0+NB-1} is the block multiplier, the others inside the block from stationarity in x_k
      sol.pi[k0 + NBs - 1] = bs.pi[K];
      for (std::size_t j = NBs - 1; j >= 1; --j) sol.pi[k0 + j - 1] = stage_adjoint(d, sol, k0 + j);
    }
    sol.x[Ns] = bs.x[Nbs];
    if constexpr (NBX > 0) {
      sol.lam_lbx[Ns] = bs.lam_lbx[Nbs];
      sol.lam_ubx[Ns] = bs.lam_ubx[Nbs];
      sol.sl_bx[Ns] = bs.sl_bx[Nbs];
      sol.su_bx[Ns] = bs.su_bx[Nbs];
      sol.lam_lbx[0].setZero();
      sol.lam_ubx[0].setZero();
      sol.sl_bx[0].setZero();
      sol.su_bx[0].setZero();
    }
    if constexpr (NG > 0) {
      sol.lam_lg[Ns] = bs.lam_lg[Nbs].template head<NG>();
      sol.lam_ug[Ns] = bs.lam_ug[Nbs].template head<NG>();
      sol.sl_g[Ns] = bs.sl_g[Nbs].template head<NG>();
      sol.su_g[Ns] = bs.su_g[Nbs].template head<NG>();
    }
    sol.objective = ocp_qp_objective(d, sol);
    sol.iterations = bs.iterations;
    sol.res_stationarity = bs.res_stationarity;
    sol.res_equality = bs.res_equality;
    sol.res_inequality = bs.res_inequality;
    sol.res_complementarity = bs.res_complementarity;
    sol.status = bs.status;
  }

  // Stage solution -> block solution (the inverse map of expand(), used for warm starts): block
  // inputs stacked, X_K = x_{K*NB}, Pi_K = pi_{K*NB+NB-1}, row multipliers and slacks 1:1.
  ROCKET_NOINLINE void condense_solution(const Solution& sol, BlockSolution& bs) const {
    for (std::size_t K = 0; K <= Nbs; ++K) {
      const std::size_t k0 = K * NBs;
      bs.x[K] = sol.x[k0];
      if constexpr (NBX > 0) {
        bs.lam_lbx[K] = sol.lam_lbx[k0];
        bs.lam_ubx[K] = sol.lam_ubx[k0];
        bs.sl_bx[K] = sol.sl_bx[k0];
        bs.su_bx[K] = sol.su_bx[k0];
      }
      bs.lam_lg[K].setZero();
      bs.lam_ug[K].setZero();
      bs.sl_g[K].setZero();
      bs.su_g[K].setZero();
      if (K == Nbs) {
        if constexpr (NG > 0) {
          bs.lam_lg[K].template head<NG>() = sol.lam_lg[Ns];
          bs.lam_ug[K].template head<NG>() = sol.lam_ug[Ns];
          bs.sl_g[K].template head<NG>() = sol.sl_g[Ns];
          bs.su_g[K].template head<NG>() = sol.su_g[Ns];
        }
        break;
      }
      bs.pi[K] = sol.pi[k0 + NBs - 1];
      for (std::size_t j = 0; j < NBs; ++j) {
        const std::size_t k = k0 + j;
        const int oj = static_cast<int>(j) * NU;
        bs.u[K].template segment<NU>(oj) = sol.u[k];
        bs.lam_lbu[K].template segment<NU>(oj) = sol.lam_lbu[k];
        bs.lam_ubu[K].template segment<NU>(oj) = sol.lam_ubu[k];
        if constexpr (NG > 0) {
          const int og = static_cast<int>(j) * NG;
          bs.lam_lg[K].template segment<NG>(og) = sol.lam_lg[k];
          bs.lam_ug[K].template segment<NG>(og) = sol.lam_ug[k];
          bs.sl_g[K].template segment<NG>(og) = sol.sl_g[k];
          bs.su_g[K].template segment<NG>(og) = sol.su_g[k];
        }
        if constexpr (NBX > 0) {
          if (j > 0) {
            const int ob = OSB + (static_cast<int>(j) - 1) * NBX;
            bs.lam_lg[K].template segment<NBX>(ob) = sol.lam_lbx[k];
            bs.lam_ug[K].template segment<NBX>(ob) = sol.lam_ubx[k];
            bs.sl_g[K].template segment<NBX>(ob) = sol.sl_bx[k];
            bs.su_g[K].template segment<NBX>(ob) = sol.su_bx[k];
          }
        }
      }
    }
  }

 private:
  // In-block workspace (reused block by block).
  std::array<Mat<NX, NX>, NBs + 1> Phi_;   // nx x nx   x_j = Phi_j X + ...
  std::array<Mat<NX, NUB>, NBs + 1> Gam_;  // nx x nu*NB   ... + Gam_j U + c_j (columns >= j*nu zero)
  std::array<Vec<NX>, NBs + 1> c_;         // nx affine offsets
  std::array<Mat<NX, NX>, NBs + 1> P_;     // nx x nx   P_j = Q_j + A_j'P_{j+1}A_j, P_NB = 0
  std::array<Vec<NX>, NBs + 1> p_;         // nx        p_j = Q_j c_j + q_j + A_j'p_{j+1}, p_NB = 0
  std::array<Mat<NX, NU>, NBs> F_;         // nx x nu   F_j = A_j'P_{j+1}B_j + S_j'

  static T shift_bound(T bound, T offset) {
    return std::fabs(bound) >= kBoundInfinity<T> || std::isnan(bound) ? bound : bound - offset;
  }

  ROCKET_QP_NOINLINE void condense_block(const Data& d, std::size_t K, BlockData& bd) {
    const std::size_t k0 = K * NBs;
    // forward: state response
    Phi_[0].setIdentity();
    Gam_[0].setZero();
    c_[0].setZero();
    for (std::size_t j = 0; j < NBs; ++j) {
      const std::size_t k = k0 + j;
      const int oj = static_cast<int>(j) * NU;
      Phi_[j + 1].noalias() = d.A[k] * Phi_[j];
      Gam_[j + 1].noalias() = d.A[k] * Gam_[j];  // columns >= j*nu of Gam_j are zero
      Gam_[j + 1].template middleCols<NU>(oj) = d.B[k];
      c_[j + 1].noalias() = d.A[k] * c_[j] + d.b[k];
    }
    // backward: Lyapunov-type cost-to-go of the in-block stage costs
    P_[NBs].setZero();
    p_[NBs].setZero();
    for (std::size_t jj = NBs; jj-- > 0;) {
      const std::size_t k = k0 + jj;
      const Mat<NX, NX> AtP = d.A[k].transpose() * P_[jj + 1];
      F_[jj].noalias() = AtP * d.B[k];
      F_[jj] += d.S[k].transpose();
      P_[jj].noalias() = AtP * d.A[k];
      P_[jj] += d.Q[k];
      p_[jj].noalias() = d.Q[k] * c_[jj] + d.A[k].transpose() * p_[jj + 1];
      p_[jj] += d.q[k];
    }
    // cost of the block:  0.5 X'Q X + U'S X + 0.5 U'R U + q'X + r'U (+ constant)
    bd.Q[K] = P_[0];
    bd.q[K] = p_[0];
    Mat<NUB, NUB>& Rb = bd.R[K];
    for (std::size_t j = 0; j < NBs; ++j) {
      const std::size_t k = k0 + j;
      const int oj = static_cast<int>(j) * NU;
      Rb.template block<NU, NU>(oj, oj).noalias() = d.R[k] + d.B[k].transpose() * P_[j + 1] * d.B[k];
      // H_ij = Gam_j(:, i)' F_j for i < j
      for (int i = 0; i < static_cast<int>(j); ++i) {
        const Mat<NU, NU> Hij = Gam_[j].template middleCols<NU>(i * NU).transpose() * F_[j];
        Rb.template block<NU, NU>(i * NU, oj) = Hij;
        Rb.template block<NU, NU>(oj, i * NU) = Hij.transpose();
      }
      bd.S[K].template middleRows<NU>(oj).noalias() = F_[j].transpose() * Phi_[j];
      bd.r[K].template segment<NU>(oj).noalias() = d.r[k] + d.S[k] * c_[j] + d.B[k].transpose() * p_[j + 1];
      bd.lbu[K].template segment<NU>(oj) = d.lbu[k];
      bd.ubu[K].template segment<NU>(oj) = d.ubu[k];
    }
    // dynamics
    bd.A[K] = Phi_[NBs];
    bd.B[K] = Gam_[NBs];
    bd.b[K] = c_[NBs];
    // state bounds of the block's first state
    bd.lbx[K] = d.lbx[k0];
    bd.ubx[K] = d.ubx[k0];
    bd.Zl_bx[K] = d.Zl_bx[k0];
    bd.Zu_bx[K] = d.Zu_bx[k0];
    bd.zl_bx[K] = d.zl_bx[k0];
    bd.zu_bx[K] = d.zu_bx[k0];
    // general rows of the in-block stages
    for (std::size_t j = 0; j < NBs; ++j) {
      const std::size_t k = k0 + j;
      const int oj = static_cast<int>(j) * NU;
      if constexpr (NG > 0) {
        const int og = static_cast<int>(j) * NG;
        bd.C[K].template middleRows<NG>(og).noalias() = d.C[k] * Phi_[j];
        bd.D[K].template middleRows<NG>(og).noalias() = d.C[k] * Gam_[j];
        bd.D[K].template block<NG, NU>(og, oj) += d.D[k];
        const Vec<NG> off = d.C[k] * c_[j];
        for (int i = 0; i < NG; ++i) {
          bd.lg[K](og + i) = shift_bound(d.lg[k](i), off(i));
          bd.ug[K](og + i) = shift_bound(d.ug[k](i), off(i));
        }
        bd.Zl_g[K].template segment<NG>(og) = d.Zl_g[k];
        bd.Zu_g[K].template segment<NG>(og) = d.Zu_g[k];
        bd.zl_g[K].template segment<NG>(og) = d.zl_g[k];
        bd.zu_g[K].template segment<NG>(og) = d.zu_g[k];
      }
      if constexpr (NBX > 0) {
        if (j == 0) continue;
        const int ob = OSB + (static_cast<int>(j) - 1) * NBX;
        for (int i = 0; i < NBX; ++i) {
          const int ix = d.idxbx[static_cast<std::size_t>(i)];
          bd.C[K].row(ob + i) = Phi_[j].row(ix);
          bd.D[K].row(ob + i) = Gam_[j].row(ix);
          bd.lg[K](ob + i) = shift_bound(d.lbx[k](i), c_[j](ix));
          bd.ug[K](ob + i) = shift_bound(d.ubx[k](i), c_[j](ix));
        }
        bd.Zl_g[K].template segment<NBX>(ob) = d.Zl_bx[k];
        bd.Zu_g[K].template segment<NBX>(ob) = d.Zu_bx[k];
        bd.zl_g[K].template segment<NBX>(ob) = d.zl_bx[k];
        bd.zu_g[K].template segment<NBX>(ob) = d.zu_bx[k];
      }
    }
  }

  void terminal_stage(const Data& d, BlockData& bd) const {
    const T inf = std::numeric_limits<T>::infinity();
    bd.Q[Nbs] = d.Q[Ns];
    bd.q[Nbs] = d.q[Ns];
    bd.lbx[Nbs] = d.lbx[Ns];
    bd.ubx[Nbs] = d.ubx[Ns];
    bd.Zl_bx[Nbs] = d.Zl_bx[Ns];
    bd.Zu_bx[Nbs] = d.Zu_bx[Ns];
    bd.zl_bx[Nbs] = d.zl_bx[Ns];
    bd.zu_bx[Nbs] = d.zu_bx[Ns];
    bd.C[Nbs].setZero();
    bd.lg[Nbs].setConstant(-inf);
    bd.ug[Nbs].setConstant(inf);
    bd.Zl_g[Nbs].setZero();
    bd.Zu_g[Nbs].setZero();
    bd.zl_g[Nbs].setZero();
    bd.zu_g[Nbs].setZero();
    if constexpr (NG > 0) {
      bd.C[Nbs].template topRows<NG>() = d.C[Ns];
      bd.lg[Nbs].template head<NG>() = d.lg[Ns];
      bd.ug[Nbs].template head<NG>() = d.ug[Ns];
      bd.Zl_g[Nbs].template head<NG>() = d.Zl_g[Ns];
      bd.Zu_g[Nbs].template head<NG>() = d.Zu_g[Ns];
      bd.zl_g[Nbs].template head<NG>() = d.zl_g[Ns];
      bd.zu_g[Nbs].template head<NG>() = d.zu_g[Ns];
    }
  }
};

// OcpQpIpm on the NB-block QP, with the interface of OcpQpIpm::solve (the SQP can swap it in).
// Warm start (settings.warm_start): the incoming stage solution (primal and dual, e.g. a shifted
// previous solution) is condensed with condense_solution() and handed to the block IPM, so the
// caller keeps a single stage-wise solution and shifts it as for OcpQpIpm.
template <typename T, typename Dims, int NB>
class PartialCondensingQpSolver {
 public:
  using Condenser = PartialCondenser<T, Dims, NB>;
  using BlockDims = typename Condenser::BlockDims;
  using Data = OcpQpData<T, Dims>;
  using Settings = OcpQpSettings<T>;
  using Solution = OcpQpSolution<T, Dims>;
  static constexpr int block_size = NB;

  [[nodiscard]] ROCKET_NOINLINE QpStatus solve(const Data& d, const Settings& s, Solution& sol) {
    sol.iterations = 0;
    if (!condenser_.condense(d, bdata_)) {
      sol.status = QpStatus::InvalidInput;
      return sol.status;
    }
    if (s.warm_start) condenser_.condense_solution(sol, bsol_);
    const QpStatus st = ipm_.solve(bdata_, s, bsol_);
    if (st == QpStatus::InvalidInput) {  // solution untouched, as OcpQpIpm
      sol.status = st;
      return st;
    }
    condenser_.expand(d, bsol_, sol);
    return st;
  }

  // Block QP and its solver (diagnostics, benchmarks).
  const OcpQpData<T, BlockDims>& block_data() const { return bdata_; }
  const OcpQpSolution<T, BlockDims>& block_solution() const { return bsol_; }
  const OcpQpIpm<T, BlockDims>& block_ipm() const { return ipm_; }
  Condenser& condenser() { return condenser_; }

 private:
  Condenser condenser_;
  OcpQpData<T, BlockDims> bdata_;
  OcpQpSolution<T, BlockDims> bsol_;
  OcpQpIpm<T, BlockDims> ipm_;
};

}  // namespace rocket::qp
