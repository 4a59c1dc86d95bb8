#pragma once
// Scratch memory of the Riccati recursion and of the interior-point iteration. Statically sized;
// lives inside the solver object (no heap). Nothing here needs to survive between solves except
// the last factorization, which x0_sensitivity() / feedback_gain0() read.

#include <array>
#include <cstddef>

#include <Eigen/Core>

namespace rocket::qp {

// Riccati recursion for the equality-constrained LQ problem
//   min sum_k 0.5 z_k'H_k z_k + g_k'z_k,  z_k = [u_k; x_k],  x_{k+1} = BA_k z_k + c_k,  x_0 given.
template <typename T, typename Dims>
struct RiccatiWorkspace {
  static constexpr int NX = Dims::nx, NU = Dims::nu, NZ = Dims::nz;
  static constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);

  // Inputs of the factorization (filled by the caller; BAt = BA' via riccati_set_dynamics()).
  std::array<Eigen::Matrix<T, NZ, NZ>, Ns + 1> H;   // nz x nz stage Hessians [R S; S' Q] (k = N: only the Q block)
  std::array<Eigen::Matrix<T, NX, NZ>, Ns> BA;      // nx x nz dynamics [B A]
  std::array<Eigen::Matrix<T, NZ, NX>, Ns> BAt;     // nz x nx its transpose (column-major products)

  // Factorization.
  std::array<Eigen::Matrix<T, NX, NX>, Ns + 1> P;   // nx x nx cost-to-go Hessians (P_0 not formed)
  std::array<Eigen::Matrix<T, NU, NU>, Ns> L;       // nu x nu lower Cholesky factor of M_uu = R + B'PB
  std::array<Eigen::Matrix<T, NX, NU>, Ns> L21;     // nx x nu  M_xu L^{-T}  (M_xu = S' + A'PB)
  std::array<Eigen::Matrix<T, NU, NX>, Ns> K;       // nu x nx  feedback gains u = K x + k
  int num_pivot_fallbacks = 0;                      // pivots replaced in the last factorization

  // Vector pass.
  std::array<Eigen::Matrix<T, NX, 1>, Ns + 1> p;    // nx cost-to-go gradients
  std::array<Eigen::Matrix<T, NU, 1>, Ns> kff;      // nu feed-forward terms
};

// Inequality variables of one stage, one entry per row [u; x[idxbx]; C x + D u] (ni rows).
// Absent sides hold t = 1, lam = 0; hard rows hold s = 0, nu = 0.
template <typename T, int NI>
struct StageIneqVars {
  using Arr = Eigen::Array<T, NI, 1>;
  Arr t_l, t_u;      // constraint slacks (>= 0): row - lb + s_l = t_l, ub - row + s_u = t_u
  Arr lam_l, lam_u;  // multipliers of the two sides (>= 0)
  Arr s_l, s_u;      // soft slacks (>= 0)
  Arr nu_l, nu_u;    // multipliers of s >= 0
};

// Rows of the per-stage inequality arrays: Dims::ni rounded up to a multiple of the SIMD packet of T
// (2 doubles / 4 floats with SSE2, 4 / 8 with AVX2, 1 on a scalar FPU), so that every array operation runs in whole
// packets (landing QP on x86-64 with AVX2: 9 -> 12 rows; with 7 rows, 7 -> 8 saved 6 % of the instructions per
// landing, docs/qp-solver.md).
// The padding rows are absent on both sides: no bounds, t = 1, every multiplier and slack 0.
template <typename T, typename Dims>
constexpr int ipm_row_storage() {
  constexpr int packet = Eigen::internal::packet_traits<T>::size;
  return (Dims::ni + packet - 1) / packet * packet;
}

template <typename T, typename Dims>
struct IpmWorkspace {
  static constexpr int NX = Dims::nx, NU = Dims::nu, NZ = Dims::nz, NG = Dims::ng;
  static constexpr int NI = ipm_row_storage<T, Dims>();
  static constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  using Arr = Eigen::Array<T, NI, 1>;
  using Vars = StageIneqVars<T, NI>;

  // Data in stage form (loaded once per solve).
  std::array<Eigen::Matrix<T, NZ, NZ>, Ns + 1> Hdata;  // nz x nz [R S; S' Q]
  std::array<Eigen::Matrix<T, NZ, 1>, Ns + 1> gdata;   // nz [r; q]
  std::array<Eigen::Matrix<T, NX, 1>, Ns> bdata;       // nx
  std::array<Eigen::Matrix<T, NG, NZ>, Ns + 1> G;      // ng x nz general rows [D C]
  std::array<Eigen::Matrix<T, NZ, NG>, Ns + 1> Gt;     // nz x ng their transpose (column-major products)
  std::array<Arr, Ns + 1> lb, ub;                      // row bounds (0 where absent)
  std::array<Arr, Ns + 1> ml, mu;                      // 1 where the lower / upper side is present
  std::array<Arr, Ns + 1> msl, msu;                    // 1 where that side is present and soft
  std::array<Arr, Ns + 1> Zl, Zu, zl, zu;              // slack weights per row (0 on hard rows)
  int num_pairs = 0;                                   // number of complementarity pairs
  // Element-wise maxima over the stages of the data's terms in the residual scales: |g|, |b|,
  // |lb|, |ub| and the soft L1 weights |zl|, |zu|.
  Eigen::Matrix<T, NZ, 1> scale_g;
  Eigen::Matrix<T, NX, 1> scale_b;
  Arr scale_bounds, scale_soft;

  // Iterate.
  std::array<Eigen::Matrix<T, NZ, 1>, Ns + 1> z;       // [u_k; x_k] (z_0's x part = x0, z_N's u part = 0)
  std::array<Eigen::Matrix<T, NX, 1>, Ns> pi;
  std::array<Vars, Ns + 1> v;

  // Residuals.
  std::array<Eigen::Matrix<T, NZ, 1>, Ns + 1> rz;      // stationarity in z
  std::array<Eigen::Matrix<T, NX, 1>, Ns> rb;          // dynamics  A x + B u + b - x+
  std::array<Arr, Ns + 1> rpl, rpu, rsl, rsu;          // primal (slack) and soft-stationarity residuals

  // Newton system (barrier terms eliminated into the stage Hessians / gradients).
  std::array<Arr, Ns + 1> inv_t_l, inv_t_u;            // 1/t
  std::array<Arr, Ns + 1> inv_s_l, inv_s_u;            // 1/s on soft sides, 0 elsewhere
  std::array<Arr, Ns + 1> inv_lam_l, inv_lam_u;        // 1/lam on present sides, 0 elsewhere
  std::array<Arr, Ns + 1> inv_nu_l, inv_nu_u;          // 1/nu on soft sides, 0 elsewhere
  std::array<Arr, Ns + 1> sig_l, sig_u;                // lam/t
  std::array<Arr, Ns + 1> inv_gam_l, inv_gam_u;        // 1/(Zl + lam/t + nu/s) on soft sides, 1 elsewhere
  std::array<Arr, Ns + 1> w_l, w_u;                    // soft-row condensed right-hand sides
  std::array<Arr, Ns + 1> rcl, rcu, rnl, rnu;          // complementarity targets of the current Newton solve
  std::array<Eigen::Matrix<T, NZ, 1>, Ns + 1> grad;    // Riccati gradient of the cold start's least-squares solve
  std::array<Eigen::Matrix<T, NZ, 1>, Ns + 1> dz;      // Newton step
  std::array<Eigen::Matrix<T, NX, 1>, Ns> dpi;
  std::array<Vars, Ns + 1> dv;                         // step of the inequality variables
  // Complementarity products of the affine (predictor) step, dlam dt and dnu ds per side: all the corrector
  // needs of that step.
  std::array<Arr, Ns + 1> aff_cl, aff_cu, aff_nl, aff_nu;
};

}  // namespace rocket::qp
