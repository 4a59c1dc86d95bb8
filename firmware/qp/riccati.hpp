#pragma once
// Riccati recursion for the equality-constrained, stage-wise LQ problem
//
//   min  sum_{k=0}^{N} 0.5 z_k'H_k z_k + g_k'z_k ,   z_k = [u_k; x_k]  (u_N absent)
//   s.t. x_{k+1} = BA_k z_k + c_k ,  BA_k = [B_k A_k],  x_0 given,
//
// i.e. the linear system  H_k z_k + g_k + BA_k' pi_k - [0; pi_{k-1}] = 0  plus the dynamics.
// The IPM calls it with the barrier-augmented Hessians for its Newton step; it is usable on its
// own (fill ws.H and ws.BA, call riccati_set_dynamics(), factorize once, solve for any number of
// right-hand sides).
//
// Factorization, backward k = N-1..0 ("classical" form, P_k only needs to be PSD):
//   M_k = H_k + BA_k' P_{k+1} BA_k                    nz x nz
//   L_k L_k' = M_k,uu                                 nu x nu Cholesky (pivot fallback)
//   L21_k = M_k,xu L_k^{-T}   K_k = -(L21_k L_k^{-1})'   P_k = M_k,xx - L21_k L21_k'
// Only what the lower triangle of M_k needs is formed (M_uu and the x-rows M_xu, M_xx, as column-vectorized
// products); P_k is the lower triangle of its product mirrored, so exactly symmetric.
// Cost O(N (nx+nu)^3); no dense KKT matrix is ever formed.

#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "firmware/common/noinline.hpp"
#include "firmware/qp/qp_data.hpp"
#include "firmware/qp/qp_workspace.hpp"

// Large stage loops (here and in ipm.hpp) are kept out of line: it bounds the size of the
// functions the compiler has to optimize (instrumented test builds otherwise take many minutes and
// gigabytes per translation unit). Define ROCKET_QP_NOINLINE empty to let the compiler decide.
#ifndef ROCKET_QP_NOINLINE
#define ROCKET_QP_NOINLINE ROCKET_NOINLINE
#endif
// Small per-stage kernels called inside those loops: optimized builds define ROCKET_QP_INLINE as
// always-inline (firmware/CMakeLists.txt; the loop is the unit the compiler should optimize, a call
// per stage and kernel costs more than the kernel); instrumented builds leave it to the compiler.
#ifndef ROCKET_QP_INLINE
#define ROCKET_QP_INLINE inline
#endif

namespace rocket::qp {

namespace detail {

// In-place lower Cholesky of the nu x nu block M (only its lower triangle is read). Pivots that
// are not > pivot_min are replaced by max(|M_jj|, 1) (a large, safe pivot: the step in that
// direction shrinks). Returns the number of replaced pivots; a NaN pivot is left to propagate.
template <typename T, int NU, typename Derived>
ROCKET_QP_INLINE int small_cholesky(const Eigen::MatrixBase<Derived>& M, Eigen::Matrix<T, NU, NU>& L, T pivot_min) {
  int fallbacks = 0;
  L.setZero();
  for (int j = 0; j < NU; ++j) {
    T d = M(j, j);
    for (int l = 0; l < j; ++l) d -= L(j, l) * L(j, l);
    if (!(d > pivot_min) && !std::isnan(d)) {
      d = std::fmax(std::fabs(M(j, j)), T(1));
      ++fallbacks;
    }
    const T ljj = std::sqrt(d);
    L(j, j) = ljj;
    const T inv = T(1) / ljj;
    for (int i = j + 1; i < NU; ++i) {
      T s = M(i, j);
      for (int l = 0; l < j; ++l) s -= L(i, l) * L(j, l);
      L(i, j) = s * inv;
    }
  }
  return fallbacks;
}

// X = X L^{-T} in place (column-wise forward substitution; X is nr x nu).
template <typename T, int NU, int NR>
ROCKET_QP_INLINE void solve_right_lt(const Eigen::Matrix<T, NU, NU>& L, Eigen::Matrix<T, NR, NU>& X) {
  for (int j = 0; j < NU; ++j) {
    for (int l = 0; l < j; ++l) X.col(j) -= L(j, l) * X.col(l);
    X.col(j) *= T(1) / L(j, j);
  }
}

// X = X L^{-1} in place (column-wise backward substitution; X is nr x nu).
template <typename T, int NU, int NR>
ROCKET_QP_INLINE void solve_right_l(const Eigen::Matrix<T, NU, NU>& L, Eigen::Matrix<T, NR, NU>& X) {
  for (int j = NU - 1; j >= 0; --j) {
    for (int l = j + 1; l < NU; ++l) X.col(j) -= L(l, j) * X.col(l);
    X.col(j) *= T(1) / L(j, j);
  }
}

// y = L^{-1} y and y = L^{-T} y for one vector.
template <typename T, int NU>
ROCKET_QP_INLINE void solve_l(const Eigen::Matrix<T, NU, NU>& L, Eigen::Matrix<T, NU, 1>& y) {
  for (int i = 0; i < NU; ++i) {
    T s = y(i);
    for (int l = 0; l < i; ++l) s -= L(i, l) * y(l);
    y(i) = s / L(i, i);
  }
}
template <typename T, int NU>
ROCKET_QP_INLINE void solve_lt(const Eigen::Matrix<T, NU, NU>& L, Eigen::Matrix<T, NU, 1>& y) {
  for (int i = NU - 1; i >= 0; --i) {
    T s = y(i);
    for (int l = i + 1; l < NU; ++l) s -= L(l, i) * y(l);
    y(i) = s / L(i, i);
  }
}

// Factorization step of stage kk with its Hessian H (nz x nz; needs P_{kk+1}); returns the number of
// replaced pivots.
template <typename T, typename Dims>
ROCKET_QP_INLINE int riccati_factor_step(RiccatiWorkspace<T, Dims>& ws, std::size_t kk,
                                         const Eigen::Matrix<T, Dims::nz, Dims::nz>& H, T pivot_min) {
  constexpr int NX = Dims::nx, NU = Dims::nu, NZ = Dims::nz;
  Eigen::Matrix<T, NX, NZ> PBA;
  Eigen::Matrix<T, NZ, NZ> M;
  PBA.noalias() = ws.P[kk + 1].lazyProduct(ws.BA[kk]);
  // M = H + BA' P BA; everything below reads only its lower triangle, so the u-rows are formed for
  // the u-columns only (M_uu) and the x-rows in full (M_xu, M_xx), as column-vectorized products.
  M.template bottomRows<NX>() = H.template bottomRows<NX>();
  M.template bottomRows<NX>().noalias() += ws.BAt[kk].template bottomRows<NX>().lazyProduct(PBA);
  M.template topLeftCorner<NU, NU>() = H.template topLeftCorner<NU, NU>();
  M.template topLeftCorner<NU, NU>().noalias() +=
      ws.BAt[kk].template topRows<NU>().lazyProduct(PBA.template leftCols<NU>());
  const int fallbacks = small_cholesky<T, NU>(M.template topLeftCorner<NU, NU>(), ws.L[kk], pivot_min);
  Eigen::Matrix<T, NX, NU>& L21 = ws.L21[kk];
  L21 = M.template bottomLeftCorner<NX, NU>();
  solve_right_lt<T, NU, NX>(ws.L[kk], L21);
  // K' = -L21 L^{-1}
  Eigen::Matrix<T, NX, NU> Kt = -L21;
  solve_right_l<T, NU, NX>(ws.L[kk], Kt);
  ws.K[kk] = Kt.transpose();
  if (kk > 0) {
    Eigen::Matrix<T, NX, NX>& P = ws.P[kk];
    // P = M_xx - L21 L21', its lower triangle mirrored: exactly symmetric.
    P = M.template bottomRightCorner<NX, NX>();
    P.noalias() -= L21.lazyProduct(L21.transpose());
    for (int j = 0; j < NX; ++j)
      for (int i = j + 1; i < NX; ++i) P(j, i) = P(i, j);
  }
  return fallbacks;
}

// Backward vector step of stage kk for gradient gk and offset ck (needs p_{kk+1} and the
// factorization of stage kk): writes kff_kk and p_kk.
template <typename T, typename Dims>
ROCKET_QP_INLINE void riccati_vector_step(RiccatiWorkspace<T, Dims>& ws, std::size_t kk, const Eigen::Matrix<T, Dims::nz, 1>& g,
                         const Eigen::Matrix<T, Dims::nx, 1>& c) {
  constexpr int NX = Dims::nx, NU = Dims::nu, NZ = Dims::nz;
  Eigen::Matrix<T, NX, 1> pbar = ws.p[kk + 1];
  pbar.noalias() += ws.P[kk + 1].lazyProduct(c);
  Eigen::Matrix<T, NZ, 1> gk = g;
  gk.noalias() += ws.BAt[kk].lazyProduct(pbar);
  Eigen::Matrix<T, NU, 1> y = gk.template head<NU>();
  solve_l<T, NU>(ws.L[kk], y);
  if (kk > 0) {
    ws.p[kk] = gk.template tail<NX>();
    ws.p[kk].noalias() -= ws.L21[kk].lazyProduct(y);
  }
  solve_lt<T, NU>(ws.L[kk], y);
  ws.kff[kk] = -y;
}

}  // namespace detail

// Refresh ws.BAt from ws.BA (call after changing the dynamics).
template <typename T, typename Dims>
void riccati_set_dynamics(RiccatiWorkspace<T, Dims>& ws) {
  for (std::size_t k = 0; k < ws.BA.size(); ++k) ws.BAt[k] = ws.BA[k].transpose();
}

// Factorize with ws.H, ws.BA / ws.BAt. Returns the number of Cholesky pivots that had to be
// replaced (0 for a strictly convex reduced problem).
template <typename T, typename Dims>
ROCKET_QP_NOINLINE int riccati_factorize(RiccatiWorkspace<T, Dims>& ws, T pivot_min) {
  constexpr int NX = Dims::nx;
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  int fallbacks = 0;
  ws.P[Ns] = ws.H[Ns].template bottomRightCorner<NX, NX>();
  for (std::size_t kk = Ns; kk-- > 0;) fallbacks += detail::riccati_factor_step(ws, kk, ws.H[kk], pivot_min);
  ws.num_pivot_fallbacks = fallbacks;
  return fallbacks;
}

// Factorization and backward vector pass in one sweep (the same result as riccati_factorize()
// followed by the first half of riccati_solve(); finish with riccati_forward()), with stage k's
// Hessian and gradient produced on demand by stage(k, H_k, g_k) just before stage k is factored
// (k = N, N-1, ..., 0; g_0's x part and g_N's u part are ignored; at k = N only H_N's Q block is read),
// so a caller can form both inside the sweep. H_k is a per-stage temporary: ws.H is neither read nor
// written, and the sweep's working set is one Hessian smaller per stage. Returns the number of
// replaced pivots.
template <typename T, typename Dims, typename StageFn>
ROCKET_QP_INLINE int riccati_factorize_backward_staged(
    RiccatiWorkspace<T, Dims>& ws, const std::array<Eigen::Matrix<T, Dims::nx, 1>, static_cast<std::size_t>(Dims::horizon)>& c,
    T pivot_min, StageFn&& stage) {
  constexpr int NX = Dims::nx, NZ = Dims::nz;
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  int fallbacks = 0;
  Eigen::Matrix<T, NZ, NZ> Hk;
  Eigen::Matrix<T, NZ, 1> gk;
  stage(Ns, Hk, gk);
  ws.P[Ns] = Hk.template bottomRightCorner<NX, NX>();
  ws.p[Ns] = gk.template tail<NX>();
  for (std::size_t kk = Ns; kk-- > 0;) {
    stage(kk, Hk, gk);
    fallbacks += detail::riccati_factor_step(ws, kk, Hk, pivot_min);
    detail::riccati_vector_step(ws, kk, gk, c[kk]);
  }
  ws.num_pivot_fallbacks = fallbacks;
  return fallbacks;
}

// Backward vector pass with the last factorization. The gradient of stage k is produced on
// demand by grad(k, g_k) (nz; called for k = N, N-1, ..., 0; g_0's x part and g_N's u part are
// ignored), so a caller can form it inside the sweep.
template <typename T, typename Dims, typename GradFn>
ROCKET_QP_INLINE void riccati_backward(RiccatiWorkspace<T, Dims>& ws,
                      const std::array<Eigen::Matrix<T, Dims::nx, 1>, static_cast<std::size_t>(Dims::horizon)>& c,
                      GradFn&& grad) {
  constexpr int NX = Dims::nx, NZ = Dims::nz;
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  Eigen::Matrix<T, NZ, 1> gk;
  grad(Ns, gk);
  ws.p[Ns] = gk.template tail<NX>();
  for (std::size_t kk = Ns; kk-- > 0;) {
    grad(kk, gk);
    detail::riccati_vector_step(ws, kk, gk, c[kk]);
  }
}

// Forward substitution after a backward pass: writes z (z_0's x part = x0, z_N's u part = 0) and
// the dynamics multipliers pi. on_stage(k) is called as soon as z_k (and pi_k, k < N) is final,
// for k = 0..N, so a caller can use each stage inside the sweep.
template <typename T, typename Dims, typename StageFn>
ROCKET_QP_INLINE void riccati_forward(const RiccatiWorkspace<T, Dims>& ws,
                     const std::array<Eigen::Matrix<T, Dims::nx, 1>, static_cast<std::size_t>(Dims::horizon)>& c,
                     const Eigen::Matrix<T, Dims::nx, 1>& x0,
                     std::array<Eigen::Matrix<T, Dims::nz, 1>, static_cast<std::size_t>(Dims::horizon) + 1>& z,
                     std::array<Eigen::Matrix<T, Dims::nx, 1>, static_cast<std::size_t>(Dims::horizon)>& pi,
                     StageFn&& on_stage) {
  constexpr int NX = Dims::nx, NU = Dims::nu;
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  z[0].template tail<NX>() = x0;
  for (std::size_t k = 0; k < Ns; ++k) {
    z[k].template head<NU>() = ws.kff[k];
    z[k].template head<NU>().noalias() += ws.K[k].lazyProduct(z[k].template tail<NX>());
    z[k + 1].template tail<NX>() = c[k];
    z[k + 1].template tail<NX>().noalias() += ws.BA[k].lazyProduct(z[k]);
    pi[k] = ws.p[k + 1];
    pi[k].noalias() += ws.P[k + 1].lazyProduct(z[k + 1].template tail<NX>());
    on_stage(k);
  }
  z[Ns].template head<NU>().setZero();
  on_stage(Ns);
}

// Solve the LQ problem for gradients g (nz each; g_0's x part and g_N's u part are ignored),
// dynamics offsets c and initial state x0, with the last factorization. Writes z (z_0's x part =
// x0, z_N's u part = 0) and the dynamics multipliers pi.
template <typename T, typename Dims>
ROCKET_QP_NOINLINE void riccati_solve(RiccatiWorkspace<T, Dims>& ws,
                   const std::array<Eigen::Matrix<T, Dims::nz, 1>, static_cast<std::size_t>(Dims::horizon) + 1>& g,
                   const std::array<Eigen::Matrix<T, Dims::nx, 1>, static_cast<std::size_t>(Dims::horizon)>& c,
                   const Eigen::Matrix<T, Dims::nx, 1>& x0,
                   std::array<Eigen::Matrix<T, Dims::nz, 1>, static_cast<std::size_t>(Dims::horizon) + 1>& z,
                   std::array<Eigen::Matrix<T, Dims::nx, 1>, static_cast<std::size_t>(Dims::horizon)>& pi) {
  riccati_backward(ws, c, [&g](std::size_t k, Eigen::Matrix<T, Dims::nz, 1>& gk) { gk = g[k]; });
  riccati_forward(ws, c, x0, z, pi, [](std::size_t) {});
}

// Closed-loop forward substitution with the gains only: du_k = K_k dx_k, dx_{k+1} = A dx_k + B du_k,
// dx_0 = dx0 (the first-order response of the last solve to a change of x0).
template <typename T, typename Dims>
void riccati_gain_rollout(const RiccatiWorkspace<T, Dims>& ws, const Eigen::Matrix<T, Dims::nx, 1>& dx0,
                          std::array<Eigen::Matrix<T, Dims::nu, 1>, static_cast<std::size_t>(Dims::horizon)>& du,
                          std::array<Eigen::Matrix<T, Dims::nx, 1>, static_cast<std::size_t>(Dims::horizon) + 1>& dx) {
  constexpr int NX = Dims::nx, NU = Dims::nu;
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  dx[0] = dx0;
  for (std::size_t k = 0; k < Ns; ++k) {
    du[k].noalias() = ws.K[k].lazyProduct(dx[k]);
    dx[k + 1].noalias() = ws.BA[k].template leftCols<NU>().lazyProduct(du[k]);
    dx[k + 1].noalias() += ws.BA[k].template rightCols<NX>().lazyProduct(dx[k]);
  }
}

// Load the equality-constrained part of an OcpQpData (cost and dynamics; inequalities ignored)
// into ws.H / ws.BA and the matching gradients g and offsets c.
template <typename T, typename Dims>
void riccati_load(const OcpQpData<T, Dims>& d, RiccatiWorkspace<T, Dims>& ws,
                  std::array<Eigen::Matrix<T, Dims::nz, 1>, static_cast<std::size_t>(Dims::horizon) + 1>& g,
                  std::array<Eigen::Matrix<T, Dims::nx, 1>, static_cast<std::size_t>(Dims::horizon)>& c) {
  constexpr int NX = Dims::nx, NU = Dims::nu;
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  for (std::size_t k = 0; k < Ns; ++k) {
    ws.H[k].template topLeftCorner<NU, NU>() = d.R[k];
    ws.H[k].template topRightCorner<NU, NX>() = d.S[k];
    ws.H[k].template bottomLeftCorner<NX, NU>() = d.S[k].transpose();
    ws.H[k].template bottomRightCorner<NX, NX>() = d.Q[k];
    ws.BA[k].template leftCols<NU>() = d.B[k];
    ws.BA[k].template rightCols<NX>() = d.A[k];
    g[k].template head<NU>() = d.r[k];
    g[k].template tail<NX>() = d.q[k];
    c[k] = d.b[k];
  }
  riccati_set_dynamics(ws);
  ws.H[Ns].setZero();
  ws.H[Ns].template bottomRightCorner<NX, NX>() = d.Q[Ns];
  g[Ns].setZero();
  g[Ns].template tail<NX>() = d.q[Ns];
}

}  // namespace rocket::qp
