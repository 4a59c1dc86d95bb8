#pragma once
// Structure-exploiting primal-dual interior-point solver for OcpQpData (Mehrotra predictor-
// corrector). Each iteration eliminates the inequality slacks, soft slacks and their multipliers
// diagonally into the stage Hessians and gradients and computes the Newton step with one Riccati
// factorization (riccati.hpp) and two vector passes (predictor, corrector): O(N (nx+nu)^3) per
// iteration. All memory is inside the object: no heap, no exceptions. See docs/qp-solver.md.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "firmware/common/clock.hpp"
#include "firmware/common/noinline.hpp"
#include "firmware/qp/ocp_qp_objective.hpp"
#include "firmware/qp/qp_data.hpp"
#include "firmware/qp/qp_dims.hpp"
#include "firmware/qp/qp_settings.hpp"
#include "firmware/qp/qp_solution.hpp"
#include "firmware/qp/qp_status.hpp"
#include "firmware/qp/qp_workspace.hpp"
#include "firmware/qp/riccati.hpp"

namespace rocket::qp {

template <typename T, typename Dims>
class OcpQpIpm {
 public:
  static constexpr int NX = Dims::nx, NU = Dims::nu, N = Dims::horizon, NBX = Dims::nbx,
                       NG = Dims::ng, NZ = Dims::nz;
  static constexpr int NI = ipm_row_storage<T, Dims>();  // rows [u; x[idxbx]; G z; padding]
  static constexpr int NPAD = NI - Dims::ni;
  static constexpr std::size_t Ns = static_cast<std::size_t>(N);
  static constexpr int OB = NU;        // first state-bound row
  static constexpr int OG = NU + NBX;  // first general row
  template <int R>
  using Vec = Eigen::Matrix<T, R, 1>;
  using Arr = Eigen::Array<T, NI, 1>;
  using Data = OcpQpData<T, Dims>;
  using Settings = OcpQpSettings<T>;
  using Solution = OcpQpSolution<T, Dims>;
  using Vars = StageIneqVars<T, NI>;

  // Solve the QP. With settings.warm_start, sol (primal and dual, e.g. a shifted previous
  // solution) is the starting point; otherwise a cold start is built from the data. On return sol
  // holds the last iterate (always finite), its residuals, iteration count and status. The deadline
  // (inactive by default) is checked between iterations, after the first: past it the last iterate is
  // returned with BudgetExhausted.
  [[nodiscard]] ROCKET_NOINLINE QpStatus solve(const Data& d, const Settings& s, Solution& sol,
                                               const Deadline& deadline = Deadline{}) {
    sol.iterations = 0;
    pending_alpha_ = T(0);
    inertia_shift_ = T(0);
    last_inertia_shift_ = T(0);
    have_factorization_ = false;
    if (!validate(d, s)) {
      sol.status = QpStatus::InvalidInput;
      return sol.status;
    }
    load(d);
    if (s.warm_start) {
      init_warm(d, s, sol);
    } else {
      init_cold(d, s);
    }
    QpStatus status = QpStatus::MaxIterations;
    int it = 0;
    for (;; ++it) {
      const Residuals res = evaluate_iterate();
      last_res_ = res;
      if (!res.finite) {
        status = QpStatus::NonFinite;  // only possible at the start point (steps are checked)
        break;
      }
      if (res.stat <= s.tol_stationarity && res.eq <= s.tol_equality && res.ineq <= s.tol_inequality &&
          res.comp <= s.tol_complementarity) {
        status = QpStatus::Solved;
        break;
      }
      if (it >= s.max_iterations) {
        status = QpStatus::MaxIterations;
        break;
      }
      if (it > 0 && deadline.expired()) {
        status = QpStatus::BudgetExhausted;
        break;
      }
      if (res.dual_norm > s.divergence_threshold * data_scale_ &&
          (res.eq > s.tol_equality || res.ineq > s.tol_inequality)) {
        status = QpStatus::Infeasible;
        break;
      }
      const QpStatus step_status = iterate(s, res.mu, T(0.1) * s.tol_complementarity * res.stat_scale);
      if (step_status != QpStatus::Solved) {
        status = step_status;
        break;
      }
    }
    sol.iterations = it;
    write_solution(d, sol);
    if (!solution_finite(sol)) {  // only for a non-finite start point (overflowing data)
      sol.set_zero();
      sol.x[0] = d.x0;
      sol.objective = T(0);
      status = QpStatus::NonFinite;
    }
    sol.status = status;
    return status;
  }

  // First-order change (du, dx) of the last solution for a change dx0 of x0 (tangential predictor
  // of the last Newton factorization: one forward substitution with the gains K_k). dx[0] = dx0.
  ROCKET_NOINLINE void x0_sensitivity(const Vec<NX>& dx0, std::array<Vec<NU>, Ns>& du,
                                      std::array<Vec<NX>, Ns + 1>& dx) const {
    riccati_gain_rollout(rws_, dx0, du, dx);
  }

  // First-order change (du, dx) of the last solution for a change db of the dynamics offsets b_k, the
  // barrier terms frozen (the last Newton factorization: one backward and one forward substitution with
  // zero gradient; dx[0] = 0). False without a factorization. Overwrites the factorization's vector
  // terms and the step scratch, not the gains (x0_sensitivity() is unaffected).
  ROCKET_NOINLINE bool offset_sensitivity(const std::array<Vec<NX>, Ns>& db, std::array<Vec<NU>, Ns>& du,
                                          std::array<Vec<NX>, Ns + 1>& dx) {
    if (!have_factorization_) return false;
    auto& w = ws_;
    const Vec<NX> zero_x0 = Vec<NX>::Zero();
    riccati_backward(rws_, db, [](std::size_t, Vec<NZ>& gk) { gk.setZero(); });
    riccati_forward(rws_, db, zero_x0, w.dz, w.dpi, [](std::size_t) {});
    for (std::size_t k = 0; k <= Ns; ++k) {
      if (k < Ns) du[k] = w.dz[k].template head<NU>();
      dx[k] = w.dz[k].template tail<NX>();
    }
    return true;
  }

  // K_0 of the last factorization (u_0 ~ u_0* + K_0 (x0 - x0*)); zero before the first solve.
  const Eigen::Matrix<T, NU, NX>& feedback_gain0() const { return rws_.K[0]; }

  // The gains of the last factorization, all that feedback_gain0() and x0_sensitivity() read: saved before a
  // solve whose result may be discarded and put back after it (SqpSolver's RTI refinement). The rest of the
  // factorization is not put back, so offset_sensitivity() needs a new solve after restore_gains().
  struct Gains {
    std::array<Eigen::Matrix<T, NU, NX>, Ns> K;   // nu x nx feedback gains
    std::array<Eigen::Matrix<T, NX, NZ>, Ns> BA;  // nx x nz dynamics [B A] of the rollout
    int last_fallbacks = 0;
  };
  void save_gains(Gains& g) const {
    g.K = rws_.K;
    g.BA = rws_.BA;
    g.last_fallbacks = last_fallbacks_;
  }
  void restore_gains(const Gains& g) {
    rws_.K = g.K;
    rws_.BA = g.BA;
    last_fallbacks_ = g.last_fallbacks;
    have_factorization_ = false;
  }

  // Diagnostics.
  bool has_factorization() const { return have_factorization_; }
  int pivot_fallbacks() const { return total_fallbacks_; }
  // Pivots replaced in the last factorization (0: the reduced Hessian with the barrier terms of the
  // last iterate was positive definite, so a solved QP is a strict local minimum of its model).
  int last_pivot_fallbacks() const { return last_fallbacks_; }
  // Diagonal scaling delta of the last iteration's factorization (settings.inertia_shift; 0: unmodified).
  T last_inertia_shift() const { return last_inertia_shift_; }
  const RiccatiWorkspace<T, Dims>& riccati_workspace() const { return rws_; }
  // The barrier-augmented stage Hessians (nz x nz) at the current iterate, what a next iteration would factorize
  // (an iteration forms them one stage at a time and keeps none): for measurement programs. Overwrites the
  // iteration's scratch only.
  ROCKET_NOINLINE void barrier_hessians(const Settings& s, std::array<Eigen::Matrix<T, NZ, NZ>, Ns + 1>& H) {
    for (std::size_t k = 0; k <= Ns; ++k) stage_barrier(k, s, H[k]);
  }

  OcpQpIpm() {
    for (auto& Kk : rws_.K) Kk.setZero();
  }

 private:
  struct Residuals {
    T stat = T(0), eq = T(0), ineq = T(0), comp = T(0);
    T mu = T(0);
    T stat_scale = T(1);  // normalization of stationarity and complementarity
    T dual_norm = T(0);
    bool finite = true;
  };

  RiccatiWorkspace<T, Dims> rws_;
  IpmWorkspace<T, Dims> ws_;
  std::array<int, static_cast<std::size_t>(NBX)> idxbx_{};
  Residuals last_res_;
  T data_scale_ = T(1);
  int total_fallbacks_ = 0;
  int last_fallbacks_ = 0;
  T factor_shift_ = T(0);        // delta added by stage_barrier() (inertia correction of this factorization)
  T inertia_shift_ = T(0);       // delta of the previous iteration, if it made its factorization pivot-free
  T last_inertia_shift_ = T(0);  // delta of the last iteration's factorization
  bool have_factorization_ = false;
  T pending_alpha_ = T(0);       // step length of the last iteration, not yet applied (evaluate_iterate() applies it)

  static bool present_lower(T v) { return v > -kBoundInfinity<T>; }
  static bool present_upper(T v) { return v < kBoundInfinity<T>; }

  // ---------------------------------------------------------------- input checks
  static bool check_sides(T lo, T hi, bool soft) {
    if (std::isnan(lo) || std::isnan(hi)) return false;
    if (lo >= kBoundInfinity<T> || hi <= -kBoundInfinity<T>) return false;  // empty side
    if (!soft && present_lower(lo) && present_upper(hi) && lo > hi) return false;
    return true;
  }
  static bool check_weights(T Z, T z, bool soft_present) {
    if (!soft_present) return true;
    return std::isfinite(Z) && std::isfinite(z) && Z >= T(0) && z >= T(0) && (Z > T(0) || z > T(0));
  }

  ROCKET_QP_NOINLINE bool validate(const Data& d, const Settings& s) const {
    if (s.max_iterations < 0 || !(s.fraction_to_boundary > T(0) && s.fraction_to_boundary < T(1)) ||
        !(s.mu0 > T(0)) || !(s.regularization >= T(0)) || !(s.min_step >= T(0)) ||
        !(s.warm_start_floor > T(0)) || !(s.warm_start_mu > T(0)) || !(s.divergence_threshold > T(0)) ||
        !(s.inertia_shift >= T(0)) || s.inertia_shift_attempts < 0)
      return false;
    if (!d.x0.allFinite()) return false;
    for (std::size_t i = 0; i < static_cast<std::size_t>(NBX); ++i)
      if (d.idxbx[i] < 0 || d.idxbx[i] >= NX) return false;
    for (std::size_t k = 0; k < Ns; ++k) {
      if (!d.A[k].allFinite() || !d.B[k].allFinite() || !d.b[k].allFinite() || !d.S[k].allFinite() ||
          !d.R[k].allFinite() || !d.r[k].allFinite() || !d.D[k].allFinite())
        return false;
      for (int i = 0; i < NU; ++i)
        if (!check_sides(d.lbu[k](i), d.ubu[k](i), false)) return false;
    }
    for (std::size_t k = 0; k <= Ns; ++k) {
      if (!d.Q[k].allFinite() || !d.q[k].allFinite() || !d.C[k].allFinite()) return false;
      for (int i = 0; i < NBX; ++i) {
        if (k == 0) break;
        const bool soft = d.soft_bx[static_cast<std::size_t>(i)];
        const T lo = d.lbx[k](i), hi = d.ubx[k](i);
        if (!check_sides(lo, hi, soft)) return false;
        if (!check_weights(d.Zl_bx[k](i), d.zl_bx[k](i), soft && present_lower(lo))) return false;
        if (!check_weights(d.Zu_bx[k](i), d.zu_bx[k](i), soft && present_upper(hi))) return false;
      }
      for (int i = 0; i < NG; ++i) {
        const bool soft = d.soft_g[static_cast<std::size_t>(i)];
        const T lo = d.lg[k](i), hi = d.ug[k](i);
        if (!check_sides(lo, hi, soft)) return false;
        if (!check_weights(d.Zl_g[k](i), d.zl_g[k](i), soft && present_lower(lo))) return false;
        if (!check_weights(d.Zu_g[k](i), d.zu_g[k](i), soft && present_upper(hi))) return false;
      }
    }
    return true;
  }

  // ---------------------------------------------------------------- data in stage form
  ROCKET_QP_NOINLINE void load(const Data& d) {
    auto& w = ws_;
    idxbx_ = d.idxbx;
    T scale = T(1);
    int pairs = 0;
    w.scale_g.setZero();
    w.scale_b.setZero();
    w.scale_bounds.setZero();
    w.scale_soft.setZero();
    for (std::size_t k = 0; k <= Ns; ++k) {
      auto& H = w.Hdata[k];
      auto& g = w.gdata[k];
      H.setZero();
      g.setZero();
      H.template bottomRightCorner<NX, NX>() = d.Q[k];
      g.template tail<NX>() = d.q[k];
      w.G[k].setZero();
      w.G[k].template rightCols<NX>() = d.C[k];
      if (k < Ns) {
        H.template topLeftCorner<NU, NU>() = d.R[k];
        H.template topRightCorner<NU, NX>() = d.S[k];
        H.template bottomLeftCorner<NX, NU>() = d.S[k].transpose();
        g.template head<NU>() = d.r[k];
        w.G[k].template leftCols<NU>() = d.D[k];
      }
      w.Gt[k] = w.G[k].transpose();
      if (k < Ns) {
        w.bdata[k] = d.b[k];
        rws_.BA[k].template leftCols<NU>() = d.B[k];
        rws_.BA[k].template rightCols<NX>() = d.A[k];
        rws_.BAt[k] = rws_.BA[k].transpose();
      }
      if (k == 0) g.template tail<NX>().setZero();  // x_0 is fixed: its gradient is a constant
      scale = std::max(scale, g.template lpNorm<Eigen::Infinity>());

      Arr& lb = w.lb[k];
      Arr& ub = w.ub[k];
      Arr& ml = w.ml[k];
      Arr& mu = w.mu[k];
      Arr& msl = w.msl[k];
      Arr& msu = w.msu[k];
      lb.setZero();
      ub.setZero();
      ml.setZero();
      mu.setZero();
      msl.setZero();
      msu.setZero();
      w.Zl[k].setZero();
      w.Zu[k].setZero();
      w.zl[k].setZero();
      w.zu[k].setZero();
      auto set_row = [&](int i, T lo, T hi, bool soft, T Zl, T Zu, T zl, T zu) {
        if (present_lower(lo)) {
          lb(i) = lo;
          ml(i) = T(1);
          if (soft) {
            msl(i) = T(1);
            w.Zl[k](i) = Zl;
            w.zl[k](i) = zl;
          }
        }
        if (present_upper(hi)) {
          ub(i) = hi;
          mu(i) = T(1);
          if (soft) {
            msu(i) = T(1);
            w.Zu[k](i) = Zu;
            w.zu[k](i) = zu;
          }
        }
      };
      if (k < Ns)
        for (int i = 0; i < NU; ++i) set_row(i, d.lbu[k](i), d.ubu[k](i), false, T(0), T(0), T(0), T(0));
      if (k > 0)
        for (int i = 0; i < NBX; ++i)
          set_row(OB + i, d.lbx[k](i), d.ubx[k](i), d.soft_bx[static_cast<std::size_t>(i)], d.Zl_bx[k](i),
                  d.Zu_bx[k](i), d.zl_bx[k](i), d.zu_bx[k](i));
      for (int i = 0; i < NG; ++i)
        set_row(OG + i, d.lg[k](i), d.ug[k](i), d.soft_g[static_cast<std::size_t>(i)], d.Zl_g[k](i), d.Zu_g[k](i),
                d.zl_g[k](i), d.zu_g[k](i));
      pairs += static_cast<int>(ml.sum() + mu.sum() + msl.sum() + msu.sum());
      w.scale_g = w.scale_g.cwiseMax(g.cwiseAbs());
      if (k < Ns) w.scale_b = w.scale_b.cwiseMax(w.bdata[k].cwiseAbs());
      w.scale_bounds = w.scale_bounds.max(lb.abs()).max(ub.abs());  // 0 on absent sides
      w.scale_soft = w.scale_soft.max(w.zl[k].abs()).max(w.zu[k].abs());
    }
    w.num_pairs = pairs;
    data_scale_ = scale;
  }

  // ---------------------------------------------------------------- stage row operators
  // rows = [u; x[idxbx]; G z]
  ROCKET_QP_INLINE void rows(std::size_t k, const Vec<NZ>& z, Arr& out) const {
    out.template head<NU>() = z.template head<NU>().array();
    for (int i = 0; i < NBX; ++i) out(OB + i) = z(NU + idxbx_[static_cast<std::size_t>(i)]);
    if constexpr (NG > 0) out.template segment<NG>(OG) = ws_.Gt[k].transpose().lazyProduct(z).array();
    if constexpr (NPAD > 0) out.template tail<NPAD>().setZero();
  }
  // out += rows' y
  ROCKET_QP_INLINE void add_rows_transpose(std::size_t k, const Arr& y, Vec<NZ>& out) const {
    out.template head<NU>() += y.template head<NU>().matrix();
    for (int i = 0; i < NBX; ++i) out(NU + idxbx_[static_cast<std::size_t>(i)]) += y(OB + i);
    if constexpr (NG > 0) out.noalias() += ws_.Gt[k].lazyProduct(y.template segment<NG>(OG).matrix());
  }
  // H += rows' diag(sig) rows
  ROCKET_QP_INLINE void add_rows_weighted(std::size_t k, const Arr& sig, Eigen::Matrix<T, NZ, NZ>& H) const {
    for (int i = 0; i < NU; ++i) H(i, i) += sig(i);
    for (int i = 0; i < NBX; ++i) {
      const int j = NU + idxbx_[static_cast<std::size_t>(i)];
      H(j, j) += sig(OB + i);
    }
    if constexpr (NG > 0) {
      // column by column: H(:, j) += (G' diag(sig)) G(:, j), a packet-wise sum of NG scaled columns
      const Eigen::Matrix<T, NZ, NG> GtS = ws_.Gt[k] * sig.template segment<NG>(OG).matrix().asDiagonal();
      for (int j = 0; j < NZ; ++j) H.col(j).noalias() += GtS.lazyProduct(ws_.G[k].col(j));
    }
  }

  static T safe_max_abs(const Arr& a) { return a.abs().maxCoeff(); }

  // ---------------------------------------------------------------- residuals
  // One sweep over the stages at the current iterate: all residuals (stored in the workspace) and
  // their scaled inf-norms, accumulated element-wise and reduced once at the end. The last
  // iteration's step (pending_alpha_) is applied in the same sweep, stage k just before its
  // residuals (the dynamics residual of interval k-1 is formed at stage k, after both ends moved).
  // The Newton terms (stage_barrier, stage_rhs) are formed later, inside the factorization sweep of
  // iterate(), so a converged iterate costs nothing more.
  ROCKET_QP_NOINLINE Residuals evaluate_iterate() {
    auto& w = ws_;
    Residuals res;
    // |residual| and |terms| maxima; the data's own terms are maximized once per solve in load()
    Vec<NZ> rz_acc = Vec<NZ>::Zero(), sz_acc = w.scale_g;          // stationarity
    Arr rs_acc = Arr::Zero(), ss_acc = w.scale_soft;               // soft stationarity
    Arr rp_acc = Arr::Zero(), sp_acc = w.scale_bounds;             // inequality rows
    Arr comp_acc = Arr::Zero(), dual_acc = Arr::Zero();
    Vec<NX> rb_acc = Vec<NX>::Zero(), sb_acc = w.scale_b;          // dynamics
    Vec<NX> pi_acc = Vec<NX>::Zero();
    T mu_sum = T(0);
    const T alpha = pending_alpha_;  // the last iteration's step, applied stage by stage in this sweep
    pending_alpha_ = T(0);
    for (std::size_t k = 0; k <= Ns; ++k) {
      if (alpha != T(0)) apply_step(k, alpha);
      const Vec<NZ>& z = w.z[k];
      const Vars& v = w.v[k];
      Vec<NZ>& rz = w.rz[k];
      Vec<NZ> term = w.Hdata[k].lazyProduct(z);  // H z
      rz = term + w.gdata[k];
      if (k == 0) term.template tail<NX>().setZero();
      sz_acc = sz_acc.cwiseMax(term.cwiseAbs());
      if (k < Ns) {
        term.noalias() = rws_.BAt[k].lazyProduct(w.pi[k]);  // [B'; A'] pi_k
        if (k == 0) term.template tail<NX>().setZero();
        rz += term;
        sz_acc = sz_acc.cwiseMax(term.cwiseAbs());
        pi_acc = pi_acc.cwiseMax(w.pi[k].cwiseAbs());
      }
      if (k > 0) {
        rz.template tail<NX>() -= w.pi[k - 1];
        sz_acc.template tail<NX>() = sz_acc.template tail<NX>().cwiseMax(w.pi[k - 1].cwiseAbs());
      }
      term.setZero();
      add_rows_transpose(k, v.lam_l - v.lam_u, term);  // G'(lam_l - lam_u)
      if (k == 0) term.template tail<NX>().setZero();
      rz -= term;
      if (k == 0) rz.template tail<NX>().setZero();
      sz_acc = sz_acc.cwiseMax(term.cwiseAbs());
      rz_acc = rz_acc.cwiseMax(rz.cwiseAbs());

      // soft-slack stationarity: zl + Zl s_l - lam_l - nu_l
      const Arr& msl = w.msl[k];
      const Arr& msu = w.msu[k];
      const Arr Zsl = w.Zl[k] * v.s_l, Zsu = w.Zu[k] * v.s_u;
      w.rsl[k] = msl * (w.zl[k] + Zsl - v.lam_l - v.nu_l);
      w.rsu[k] = msu * (w.zu[k] + Zsu - v.lam_u - v.nu_u);
      rs_acc = rs_acc.max(w.rsl[k].abs()).max(w.rsu[k].abs());
      ss_acc = ss_acc.max(Zsl.abs()).max(Zsu.abs()).max(msl * v.lam_l)
                   .max(msu * v.lam_u).max(v.nu_l).max(v.nu_u);
      dual_acc = dual_acc.max(v.lam_l).max(v.lam_u).max(v.nu_l).max(v.nu_u);

      // primal inequality residuals
      const Arr& ml = w.ml[k];
      const Arr& mu = w.mu[k];
      Arr row;
      rows(k, z, row);
      w.rpl[k] = ml * (row - w.lb[k] + v.s_l - v.t_l);
      w.rpu[k] = mu * (w.ub[k] - row + v.s_u - v.t_u);
      rp_acc = rp_acc.max(w.rpl[k].abs()).max(w.rpu[k].abs());
      sp_acc = sp_acc.max((ml.max(mu) * row).abs()).max(v.s_l).max(v.s_u);

      // complementarity
      const Arr cl = v.lam_l * v.t_l, cu = v.lam_u * v.t_u, nl = v.nu_l * v.s_l, nu = v.nu_u * v.s_u;
      comp_acc = comp_acc.max(cl).max(cu).max(nl).max(nu);
      mu_sum += (cl + cu + nl + nu).sum();

      // dynamics of the interval ending here (stage k's step is applied, stage k-1's was before)
      if (k > 0) {
        const Vec<NX> Az = rws_.BA[k - 1].lazyProduct(w.z[k - 1]);
        w.rb[k - 1] = Az + w.bdata[k - 1] - z.template tail<NX>();
        rb_acc = rb_acc.cwiseMax(w.rb[k - 1].cwiseAbs());
        sb_acc = sb_acc.cwiseMax(Az.cwiseAbs()).cwiseMax(z.template tail<NX>().cwiseAbs());
      }

    }
    // Each block relative to its own terms: the soft-slack rows to the slack penalties (possibly much
    // larger than the cost gradient), everything else to the cost and multiplier terms.
    const T stat_scale = std::max(T(1), sz_acc.maxCoeff());
    res.stat = std::max(rz_acc.maxCoeff() / stat_scale, rs_acc.maxCoeff() / std::max(T(1), ss_acc.maxCoeff()));
    res.eq = rb_acc.maxCoeff() / std::max(T(1), sb_acc.maxCoeff());
    res.ineq = rp_acc.maxCoeff() / std::max(T(1), sp_acc.maxCoeff());
    res.comp = comp_acc.maxCoeff() / stat_scale;
    res.stat_scale = stat_scale;
    res.mu = w.num_pairs > 0 ? mu_sum / static_cast<T>(w.num_pairs) : T(0);
    res.dual_norm = std::max(dual_acc.maxCoeff(), pi_acc.maxCoeff());
    res.finite = std::isfinite(res.stat) && std::isfinite(res.eq) && std::isfinite(res.ineq) &&
                 std::isfinite(res.comp) && std::isfinite(res.mu) && std::isfinite(res.dual_norm);
    return res;
  }

  // ---------------------------------------------------------------- start points
  static Arr soft_safe(const Arr& m, const Arr& s) { return (m > T(0)).select(s, Arr::Ones()); }
  // m / x where the mask m is 1, 0 where it is 0 (x is 0 there); nm = 1 - m. Exact: x + 0 = x.
  static Arr masked_inverse(const Arr& m, const Arr& nm, const Arr& x) { return m / (x + nm); }

  // Slack/multiplier initialization of every stage from the current z and soft slacks s.
  ROCKET_QP_NOINLINE void init_ineq(T floor_t, T floor_l, bool keep_dual) {
    auto& w = ws_;
    for (std::size_t k = 0; k <= Ns; ++k) {
      Vars& v = w.v[k];
      const Arr& ml = w.ml[k];
      const Arr& mu = w.mu[k];
      const Arr& msl = w.msl[k];
      const Arr& msu = w.msu[k];
      Arr row;
      rows(k, w.z[k], row);
      if (!keep_dual) {
        // soft: slack absorbs the violation
        v.s_l = msl * ((w.lb[k] - row).max(T(0)) + floor_t);
        v.s_u = msu * ((row - w.ub[k]).max(T(0)) + floor_t);
      } else {
        v.s_l = msl * v.s_l.max(floor_t);
        v.s_u = msu * v.s_u.max(floor_t);
      }
      v.t_l = (ml > T(0)).select((row - w.lb[k] + v.s_l).max(floor_t), Arr::Ones());
      v.t_u = (mu > T(0)).select((w.ub[k] - row + v.s_u).max(floor_t), Arr::Ones());
      if (!keep_dual) {
        v.lam_l = ml * (floor_l / v.t_l);
        v.lam_u = mu * (floor_l / v.t_u);
        v.nu_l = msl * (floor_l / soft_safe(msl, v.s_l));
        v.nu_u = msu * (floor_l / soft_safe(msu, v.s_u));
      } else {
        // every pair gets at least the complementarity floor_l
        v.lam_l = ml * v.lam_l.max(floor_l / v.t_l);
        v.lam_u = mu * v.lam_u.max(floor_l / v.t_u);
        v.nu_l = msl * (w.zl[k] + w.Zl[k] * v.s_l - v.lam_l).max(floor_l / soft_safe(msl, v.s_l));
        v.nu_u = msu * (w.zu[k] + w.Zu[k] * v.s_u - v.lam_u).max(floor_l / soft_safe(msu, v.s_u));
      }
    }
  }

  // Cold start. Primal: one Riccati solve of  min f(z) + 0.5 sum_sides (row - bound)^2  s.t. the
  // dynamics (a dynamically consistent point whose rows sit near their bounds / box centres, cf.
  // the least-squares start of Mehrotra-type solvers). Slacks: t = max(row - lb + s, 1), soft
  // slacks absorb violations; multipliers lam = mu0 / t.
  ROCKET_QP_NOINLINE void init_cold(const Data& d, const Settings& s) {
    auto& w = ws_;
    for (std::size_t k = 0; k <= Ns; ++k) {
      auto& H = rws_.H[k];
      H = w.Hdata[k];
      if (k < Ns)
        for (int i = 0; i < NU; ++i) H(i, i) += s.regularization;
      const Arr wsum = w.ml[k] + w.mu[k];
      add_rows_weighted(k, wsum, H);
      w.grad[k] = w.gdata[k];
      add_rows_transpose(k, -(w.ml[k] * w.lb[k] + w.mu[k] * w.ub[k]), w.grad[k]);
    }
    riccati_factorize(rws_, s.regularization);
    riccati_solve(rws_, w.grad, w.bdata, d.x0, w.z, w.pi);
    bool finite = true;
    for (std::size_t k = 0; k <= Ns; ++k) finite = finite && w.z[k].allFinite() && (k == Ns || w.pi[k].allFinite());
    if (!finite) {
      for (std::size_t k = 0; k <= Ns; ++k) {
        w.z[k].setZero();
        if (k < Ns) w.pi[k].setZero();
      }
      w.z[0].template tail<NX>() = d.x0;
    }
    init_ineq(T(1), s.mu0, false);
    // Scale of the multipliers: the stationarity residual without inequality multipliers ("force"
    // on every row) at the start point, projected on the rows. The start is centred: every pair gets
    // the same product mu = max(mu0, mean(force * slack)).
    for (std::size_t k = 0; k <= Ns; ++k) {
      w.v[k].lam_l.setZero();
      w.v[k].lam_u.setZero();
    }
    (void)evaluate_iterate();
    T acc = T(0);
    for (std::size_t k = 0; k <= Ns; ++k) {
      Arr force;
      rows(k, w.rz[k], force);
      if constexpr (NG > 0)
        for (int i = 0; i < NG; ++i) {
          const T n2 = w.G[k].row(i).squaredNorm();
          force(OG + i) = n2 > T(0) ? force(OG + i) / n2 : T(0);
        }
      const Vars& v = w.v[k];
      acc += (w.ml[k] * force.abs() * v.t_l).sum() + (w.mu[k] * force.abs() * v.t_u).sum();
    }
    const T mu_init = w.num_pairs > 0 ? std::max(s.mu0, acc / static_cast<T>(w.num_pairs)) : s.mu0;
    for (std::size_t k = 0; k <= Ns; ++k) {
      Vars& v = w.v[k];
      v.lam_l = w.ml[k] * (mu_init / v.t_l);
      v.lam_u = w.mu[k] * (mu_init / v.t_u);
      v.nu_l = w.msl[k] * (mu_init / soft_safe(w.msl[k], v.s_l));
      v.nu_u = w.msu[k] * (mu_init / soft_safe(w.msu[k], v.s_u));
    }
  }

  ROCKET_QP_NOINLINE void init_warm(const Data& d, const Settings& s, const Solution& sol) {
    auto& w = ws_;
    for (std::size_t k = 0; k <= Ns; ++k) {
      if (k < Ns) {
        w.z[k].template head<NU>() = sol.u[k];
        w.pi[k] = sol.pi[k];
      } else {
        w.z[k].template head<NU>().setZero();
      }
      w.z[k].template tail<NX>() = k == 0 ? d.x0 : sol.x[k];
      Vars& v = w.v[k];
      v.lam_l.setZero();
      v.lam_u.setZero();
      v.s_l.setZero();
      v.s_u.setZero();
      if (k < Ns) {
        v.lam_l.template head<NU>() = sol.lam_lbu[k].array();
        v.lam_u.template head<NU>() = sol.lam_ubu[k].array();
      }
      if constexpr (NBX > 0) {
        v.lam_l.template segment<NBX>(OB) = sol.lam_lbx[k].array();
        v.lam_u.template segment<NBX>(OB) = sol.lam_ubx[k].array();
        v.s_l.template segment<NBX>(OB) = sol.sl_bx[k].array();
        v.s_u.template segment<NBX>(OB) = sol.su_bx[k].array();
      }
      if constexpr (NG > 0) {
        v.lam_l.template segment<NG>(OG) = sol.lam_lg[k].array();
        v.lam_u.template segment<NG>(OG) = sol.lam_ug[k].array();
        v.s_l.template segment<NG>(OG) = sol.sl_g[k].array();
        v.s_u.template segment<NG>(OG) = sol.su_g[k].array();
      }
      // non-finite warm starts are replaced by zeros (then raised to the floor)
      auto sanitize = [](auto& a) { a = a.isFinite().select(a, Arr::Zero()); };
      sanitize(v.lam_l);
      sanitize(v.lam_u);
      sanitize(v.s_l);
      sanitize(v.s_u);
      if (!w.z[k].allFinite()) w.z[k].setZero();
      if (k < Ns && !w.pi[k].allFinite()) w.pi[k].setZero();
    }
    w.z[0].template tail<NX>() = d.x0;
    init_ineq(s.warm_start_floor, s.warm_start_mu * data_scale_, true);
  }

  // ---------------------------------------------------------------- Newton step
  // Barrier terms of stage k at the current iterate: reciprocals, lam/t, the soft-row condensation
  // 1/gam, and the barrier-augmented Hessian H = H_k + reg + rows' diag(sig_eff) rows (nz x nz, the
  // factorization's per-stage temporary).
  ROCKET_QP_INLINE void stage_barrier(std::size_t k, const Settings& s, Eigen::Matrix<T, NZ, NZ>& H) {
    auto& w = ws_;
    const Vars& v = w.v[k];
    const Arr& msl = w.msl[k];
    const Arr& msu = w.msu[k];
    const Arr nmsl = T(1) - msl, nmsu = T(1) - msu;  // complements of the masks (exact)
    w.inv_t_l[k] = v.t_l.inverse();
    w.inv_t_u[k] = v.t_u.inverse();
    w.inv_s_l[k] = masked_inverse(msl, nmsl, v.s_l);
    w.inv_s_u[k] = masked_inverse(msu, nmsu, v.s_u);
    w.inv_lam_l[k] = masked_inverse(w.ml[k], T(1) - w.ml[k], v.lam_l);
    w.inv_lam_u[k] = masked_inverse(w.mu[k], T(1) - w.mu[k], v.lam_u);
    w.inv_nu_l[k] = masked_inverse(msl, nmsl, v.nu_l);
    w.inv_nu_u[k] = masked_inverse(msu, nmsu, v.nu_u);
    w.sig_l[k] = v.lam_l * w.inv_t_l[k];
    w.sig_u[k] = v.lam_u * w.inv_t_u[k];
    w.inv_gam_l[k] = (msl * (w.Zl[k] + w.sig_l[k] + v.nu_l * w.inv_s_l[k]) + nmsl).inverse();
    w.inv_gam_u[k] = (msu * (w.Zu[k] + w.sig_u[k] + v.nu_u * w.inv_s_u[k]) + nmsu).inverse();
    const Arr sig_eff = w.sig_l[k] * (T(1) - msl * w.sig_l[k] * w.inv_gam_l[k]) +
                        w.sig_u[k] * (T(1) - msu * w.sig_u[k] * w.inv_gam_u[k]);
    H = w.Hdata[k];
    if (k < Ns)
      for (int i = 0; i < NU; ++i) H(i, i) += s.regularization;
    if (factor_shift_ > T(0)) {
      const T floor = T(1e-6) * w.Hdata[k].diagonal().cwiseAbs().maxCoeff();
      for (int i = (k < Ns ? 0 : NU); i < NZ; ++i) H(i, i) += factor_shift_ * std::max(std::abs(w.Hdata[k](i, i)), floor);
    }
    add_rows_weighted(k, sig_eff, H);
  }

  // Complementarity right-hand sides of stage k: the predictor's lam*t (target 0), or the
  // corrector's lam*t + dlam_aff*dt_aff - smu on present sides.
  template <bool Corrector>
  ROCKET_QP_INLINE void comp_targets(std::size_t k, T smu, Arr& rcl, Arr& rcu, Arr& rnl, Arr& rnu) const {
    const auto& w = ws_;
    const Vars& v = w.v[k];
    if constexpr (!Corrector) {
      (void)smu;
      rcl = v.lam_l * v.t_l;
      rcu = v.lam_u * v.t_u;
      rnl = v.nu_l * v.s_l;
      rnu = v.nu_u * v.s_u;
    } else {
      rcl = w.ml[k] * (v.lam_l * v.t_l + w.aff_cl[k] - smu);
      rcu = w.mu[k] * (v.lam_u * v.t_u + w.aff_cu[k] - smu);
      rnl = w.msl[k] * (v.nu_l * v.s_l + w.aff_nl[k] - smu);
      rnu = w.msu[k] * (v.nu_u * v.s_u + w.aff_nu[k] - smu);
    }
  }

  // Riccati gradient of stage k with the inequality variables eliminated (writes the soft-row
  // terms w_l, w_u that stage_recover() needs).
  template <bool Corrector>
  ROCKET_QP_INLINE void stage_rhs(std::size_t k, T smu, Vec<NZ>& grad) {
    auto& w = ws_;
    Arr& rcl = w.rcl[k];
    Arr& rcu = w.rcu[k];
    Arr& rnl = w.rnl[k];
    Arr& rnu = w.rnu[k];
    comp_targets<Corrector>(k, smu, rcl, rcu, rnl, rnu);
    const Arr& msl = w.msl[k];
    const Arr& msu = w.msu[k];
    const Arr ct_l = rcl * w.inv_t_l[k] + w.sig_l[k] * w.rpl[k];
    const Arr ct_u = rcu * w.inv_t_u[k] + w.sig_u[k] * w.rpu[k];
    w.w_l[k] = msl * (w.rsl[k] + rnl * w.inv_s_l[k] + ct_l);
    w.w_u[k] = msu * (w.rsu[k] + rnu * w.inv_s_u[k] + ct_u);
    const Arr h = (ct_l - w.sig_l[k] * w.w_l[k] * w.inv_gam_l[k]) - (ct_u - w.sig_u[k] * w.w_u[k] * w.inv_gam_u[k]);
    grad = w.rz[k];
    add_rows_transpose(k, h, grad);
  }

  // Largest step in [0,1] keeping t, lam, s, nu >= 0, accumulated stage by stage.
  struct StepBound {
    Arr acc = Arr::Zero();  // max of -dx/x
    T check = T(0);         // sum of the primal-dual step, non-finite if any entry is
    // NaN if the step is not finite.
    T alpha() const {
      const T m = acc.maxCoeff();
      if (!std::isfinite(check) || !std::isfinite(m)) return std::numeric_limits<T>::quiet_NaN();
      return m > T(1) ? T(1) / m : T(1);
    }
  };

  // Inequality steps of stage k from its Newton step dz_k (and dpi_k), added to the step bound;
  // uses the complementarity targets of the stage_rhs() of the same Newton solve.
  ROCKET_QP_INLINE void stage_recover(std::size_t k, Vars& d, StepBound& bound) {
    auto& w = ws_;
    const Vars& v = w.v[k];
    const Arr& rcl = w.rcl[k];
    const Arr& rcu = w.rcu[k];
    const Arr& rnl = w.rnl[k];
    const Arr& rnu = w.rnu[k];
    Arr dr;  // rows of the step
    rows(k, w.dz[k], dr);
    d.s_l = -w.msl[k] * (w.w_l[k] + w.sig_l[k] * dr) * w.inv_gam_l[k];
    d.s_u = -w.msu[k] * (w.w_u[k] - w.sig_u[k] * dr) * w.inv_gam_u[k];
    d.t_l = w.ml[k] * (dr + d.s_l + w.rpl[k]);
    d.t_u = w.mu[k] * (d.s_u + w.rpu[k] - dr);
    d.lam_l = -(rcl + v.lam_l * d.t_l) * w.inv_t_l[k];
    d.lam_u = -(rcu + v.lam_u * d.t_u) * w.inv_t_u[k];
    d.nu_l = -(rnl + v.nu_l * d.s_l) * w.inv_s_l[k];
    d.nu_u = -(rnu + v.nu_u * d.s_u) * w.inv_s_u[k];
    bound.acc = bound.acc.max(-d.t_l * w.inv_t_l[k]).max(-d.t_u * w.inv_t_u[k]).max(-d.lam_l * w.inv_lam_l[k])
                    .max(-d.lam_u * w.inv_lam_u[k]).max(-d.s_l * w.inv_s_l[k]).max(-d.s_u * w.inv_s_u[k])
                    .max(-d.nu_l * w.inv_nu_l[k]).max(-d.nu_u * w.inv_nu_u[k]);
    bound.check += (d.t_l + d.t_u + d.lam_l + d.lam_u + d.s_l + d.s_u + d.nu_l + d.nu_u).sum() + w.dz[k].sum();
    if (k < Ns) bound.check += w.dpi[k].sum();
  }

  // One Mehrotra predictor-corrector iteration; evaluate_iterate() has formed the residuals. Three
  // sweeps per Newton solve are fused: barrier terms, factorization and the predictor's backward
  // pass (stage by stage); forward pass with the recovery of the
  // inequality steps, their step bound and (predictor) the sums of mu_aff; the corrector's gradient is
  // formed inside its backward pass. Returns Solved when a step was found; it is taken by the next
  // evaluate_iterate() (pending_alpha_). The centring target never drops below mu_floor (a
  // tenth of the complementarity tolerance): driving the products further to zero only makes
  // lam/t, and the Newton matrix, needlessly ill-conditioned.
  ROCKET_QP_NOINLINE QpStatus iterate(const Settings& s, T mu, T mu_floor) {
    auto& w = ws_;
    const Vec<NX> zero_x0 = Vec<NX>::Zero();
    // barrier terms and predictor gradient of each stage formed inside the factorization sweep
    const auto factor = [&]() {
      return riccati_factorize_backward_staged(rws_, w.rb, s.regularization,
                                               [&](std::size_t k, Eigen::Matrix<T, NZ, NZ>& Hk, Vec<NZ>& gk) {
        stage_barrier(k, s, Hk);
        stage_rhs<false>(k, T(0), gk);
      });
    };
    factor_shift_ = T(0);
    int fb = factor();
    total_fallbacks_ += fb;
    last_fallbacks_ = fb;
    // Inertia correction (settings.inertia_shift), Ipopt's rule: first a third of the previous
    // iteration's delta (0 when that iteration needed none), then 10x per retry.
    if (fb > 0 && s.inertia_shift > T(0) && s.inertia_shift_attempts > 0) {
      factor_shift_ = std::max(s.inertia_shift, inertia_shift_ / T(3));
      for (int attempt = 1;; ++attempt) {
        fb = factor();
        if (fb == 0 || attempt >= s.inertia_shift_attempts) break;
        factor_shift_ *= T(10);
      }
      if (fb == 0) inertia_shift_ = factor_shift_;
    } else if (fb == 0) {
      inertia_shift_ = T(0);
    }
    last_inertia_shift_ = factor_shift_;
    factor_shift_ = T(0);
    have_factorization_ = true;
    // predictor (affine scaling): complementarity target 0
    // The complementarity after an affine step a is a quadratic in a, sum (lam + a dlam)(t + a dt) =
    // n mu + a c1 + a^2 c2 over all pairs: c1 and c2 are summed in the predictor's forward sweep, so
    // mu_aff needs no sweep of its own.
    StepBound pred;
    Arr c1_acc = Arr::Zero(), c2_acc = Arr::Zero();
    riccati_forward(rws_, w.rb, zero_x0, w.dz, w.dpi, [&](std::size_t k) {
      Vars d;  // the stage's affine step: only its complementarity products are kept
      stage_recover(k, d, pred);
      const Vars& v = w.v[k];
      c1_acc += v.lam_l * d.t_l + v.t_l * d.lam_l + v.lam_u * d.t_u + v.t_u * d.lam_u + v.nu_l * d.s_l +
                v.s_l * d.nu_l + v.nu_u * d.s_u + v.s_u * d.nu_u;
      w.aff_cl[k] = d.lam_l * d.t_l;
      w.aff_cu[k] = d.lam_u * d.t_u;
      w.aff_nl[k] = d.nu_l * d.s_l;
      w.aff_nu[k] = d.nu_u * d.s_u;
      c2_acc += w.aff_cl[k] + w.aff_cu[k] + w.aff_nl[k] + w.aff_nu[k];
    });
    const T alpha_aff = pred.alpha();
    if (std::isnan(alpha_aff)) return QpStatus::NonFinite;
    T sigma = T(0);
    if (w.num_pairs > 0 && mu > T(0)) {
      const T mu_aff = mu + alpha_aff * (c1_acc.sum() + alpha_aff * c2_acc.sum()) / static_cast<T>(w.num_pairs);
      const T ratio = std::min(std::max(mu_aff / mu, T(0)), T(1));
      sigma = ratio * ratio * ratio;
    }
    // corrector: target sigma*mu, second-order term of the affine step
    const T smu = std::max(sigma * mu, mu_floor);
    riccati_backward(rws_, w.rb, [&](std::size_t k, Vec<NZ>& gk) { stage_rhs<true>(k, smu, gk); });
    StepBound corr;
    riccati_forward(rws_, w.rb, zero_x0, w.dz, w.dpi,
                    [&](std::size_t k) { stage_recover(k, w.dv[k], corr); });
    const T alpha_max = corr.alpha();
    if (std::isnan(alpha_max)) return QpStatus::NonFinite;
    const T alpha = std::min(T(1), s.fraction_to_boundary * alpha_max);
    if (alpha < s.min_step) return QpStatus::MinStep;
    pending_alpha_ = alpha;  // taken by the next evaluate_iterate(), stage by stage
    return QpStatus::Solved;
  }

  // Stage k's part of the step alpha (dz, dpi, dv of the last iteration).
  ROCKET_QP_INLINE void apply_step(std::size_t k, T alpha) {
    auto& w = ws_;
    w.z[k] += alpha * w.dz[k];
    if (k < Ns) w.pi[k] += alpha * w.dpi[k];
    Vars& v = w.v[k];
    const Vars& d = w.dv[k];
    v.t_l += alpha * d.t_l;
    v.t_u += alpha * d.t_u;
    v.lam_l += alpha * d.lam_l;
    v.lam_u += alpha * d.lam_u;
    v.s_l += alpha * d.s_l;
    v.s_u += alpha * d.s_u;
    v.nu_l += alpha * d.nu_l;
    v.nu_u += alpha * d.nu_u;
  }

  // ---------------------------------------------------------------- output
  static bool solution_finite(const Solution& sol) {
    bool ok = std::isfinite(sol.objective) && std::isfinite(sol.res_stationarity) && std::isfinite(sol.res_equality) &&
              std::isfinite(sol.res_inequality) && std::isfinite(sol.res_complementarity);
    for (std::size_t k = 0; k <= Ns; ++k) {
      ok = ok && sol.x[k].allFinite() && sol.lam_lbx[k].allFinite() && sol.lam_ubx[k].allFinite() &&
           sol.lam_lg[k].allFinite() && sol.lam_ug[k].allFinite() && sol.sl_bx[k].allFinite() &&
           sol.su_bx[k].allFinite() && sol.sl_g[k].allFinite() && sol.su_g[k].allFinite();
      if (k < Ns)
        ok = ok && sol.u[k].allFinite() && sol.pi[k].allFinite() && sol.lam_lbu[k].allFinite() &&
             sol.lam_ubu[k].allFinite();
    }
    return ok;
  }

  ROCKET_QP_NOINLINE void write_solution(const Data& d, Solution& sol) const {
    const auto& w = ws_;
    for (std::size_t k = 0; k <= Ns; ++k) {
      const Vec<NZ>& z = w.z[k];
      const Vars& v = w.v[k];
      sol.x[k] = z.template tail<NX>();
      if (k < Ns) {
        sol.u[k] = z.template head<NU>();
        sol.pi[k] = w.pi[k];
        sol.lam_lbu[k] = v.lam_l.template head<NU>().matrix();
        sol.lam_ubu[k] = v.lam_u.template head<NU>().matrix();
      }
      if constexpr (NBX > 0) {
        sol.lam_lbx[k] = v.lam_l.template segment<NBX>(OB).matrix();
        sol.lam_ubx[k] = v.lam_u.template segment<NBX>(OB).matrix();
        sol.sl_bx[k] = v.s_l.template segment<NBX>(OB).matrix();
        sol.su_bx[k] = v.s_u.template segment<NBX>(OB).matrix();
      }
      if constexpr (NG > 0) {
        sol.lam_lg[k] = v.lam_l.template segment<NG>(OG).matrix();
        sol.lam_ug[k] = v.lam_u.template segment<NG>(OG).matrix();
        sol.sl_g[k] = v.s_l.template segment<NG>(OG).matrix();
        sol.su_g[k] = v.s_u.template segment<NG>(OG).matrix();
      }
    }
    sol.x[0] = d.x0;
    sol.objective = ocp_qp_objective(d, sol);  // from the stage data, constant x_0 terms included
    sol.res_stationarity = last_res_.stat;
    sol.res_equality = last_res_.eq;
    sol.res_inequality = last_res_.ineq;
    sol.res_complementarity = last_res_.comp;
  }
};

}  // namespace rocket::qp
