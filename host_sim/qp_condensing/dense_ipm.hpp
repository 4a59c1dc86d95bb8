#pragma once
// Dense primal-dual interior-point solver (Mehrotra predictor-corrector) for the fully condensed
// QP (full_condensing.hpp):
//
//   min  0.5 v'H v + g'v + sum over soft sides [ zl's_l + 0.5 s_l'diag(Zl) s_l ] (zu, Zu likewise)
//   s.t. lbv <= v <= ubv                       (NV box rows, hard)
//        lc - s_l <= C v <= uc + s_u           (NC general rows, soft where flagged), s >= 0
//
// Same iteration as OcpQpIpm (docs/qp-solver.md: slacks, barrier elimination, centring floor,
// start points, termination, status) with the Riccati recursion replaced by one dense Cholesky of
// the NV x NV Newton matrix per iteration. Row i of C has nonzeros only in its first len[i]
// columns (block lower-triangular structure of the condensed rows); products and the Newton
// matrix exploit it. Large matrices live in std::array buffers inside the objects (viewed through
// fixed-size Eigen::Map), no heap, no large stack temporaries: keep the objects in static storage.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "firmware/common/noinline.hpp"
#include "firmware/qp/ipm.hpp"  // kBoundInfinity, ROCKET_QP_NOINLINE
#include "firmware/qp/qp_settings.hpp"
#include "firmware/qp/qp_status.hpp"

namespace rocket::qp {

template <typename T, int NV, int NC>
struct DenseQpData {
  static constexpr std::size_t NVs = static_cast<std::size_t>(NV), NCs = static_cast<std::size_t>(NC);
  using MatH = Eigen::Map<Eigen::Matrix<T, NV, NV>, Eigen::Aligned16>;                    // column-major
  using MatC = Eigen::Map<Eigen::Matrix<T, NC, NV, Eigen::RowMajor>, Eigen::Aligned16>;   // row-major
  using ConstMatH = Eigen::Map<const Eigen::Matrix<T, NV, NV>, Eigen::Aligned16>;
  using ConstMatC = Eigen::Map<const Eigen::Matrix<T, NC, NV, Eigen::RowMajor>, Eigen::Aligned16>;
  using VecV = Eigen::Matrix<T, NV, 1>;
  using VecC = Eigen::Matrix<T, NC, 1>;

  alignas(16) std::array<T, NVs * NVs> H_buf;  // NV x NV Hessian (symmetric; the upper triangle is read)
  alignas(16) std::array<T, NCs * NVs> C_buf;  // NC x NV general rows
  VecV g;                                      // NV gradient
  VecV lbv, ubv;                               // NV box bounds (hard)
  VecC lc, uc;                                 // NC row bounds
  std::array<int, NCs> len;                    // nonzero leading columns of each row of C
  std::array<bool, NCs> soft;                  // soft rows
  VecC Zl, Zu, zl, zu;                         // slack weights of the rows (read on soft rows)

  MatH H() { return MatH(H_buf.data()); }
  MatC C() { return MatC(C_buf.data()); }
  ConstMatH H() const { return ConstMatH(H_buf.data()); }
  ConstMatC C() const { return ConstMatC(C_buf.data()); }
};

// Primal-dual point of the dense QP: one entry per row [v; C v] (NV + NC rows).
template <typename T, int NV, int NC>
struct DenseQpSolution {
  static constexpr int NI = NV + NC;
  Eigen::Matrix<T, NV, 1> v;
  Eigen::Array<T, NI, 1> lam_l, lam_u;  // multipliers of the lower / upper sides (0 where absent)
  Eigen::Array<T, NI, 1> s_l, s_u;      // soft slacks (0 on hard rows)
  int iterations = 0;
  T res_stationarity = T(0), res_equality = T(0), res_inequality = T(0), res_complementarity = T(0);
  QpStatus status = QpStatus::InvalidInput;
  void set_zero() {
    v.setZero();
    lam_l.setZero();
    lam_u.setZero();
    s_l.setZero();
    s_u.setZero();
  }
  DenseQpSolution() { set_zero(); }
};

template <typename T, int NV, int NC>
class DenseQpIpm {
 public:
  static constexpr int NI = NV + NC;
  static constexpr std::size_t NVs = static_cast<std::size_t>(NV), NCs = static_cast<std::size_t>(NC);
  using Data = DenseQpData<T, NV, NC>;
  using Sol = DenseQpSolution<T, NV, NC>;
  using Settings = OcpQpSettings<T>;
  using VecV = Eigen::Matrix<T, NV, 1>;
  using Arr = Eigen::Array<T, NI, 1>;

  // Same contract as OcpQpIpm::solve: warm start from sol (primal and dual) with
  // settings.warm_start; on return sol holds the last (finite) iterate and the status.
  [[nodiscard]] ROCKET_NOINLINE QpStatus solve(const Data& d, const Settings& s, Sol& sol) {
    sol.iterations = 0;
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
    Residuals res;
    for (;; ++it) {
      res = compute_residuals(d);
      if (!res.finite) {
        status = QpStatus::NonFinite;
        break;
      }
      if (res.stat <= s.tol_stationarity && res.ineq <= s.tol_inequality && res.comp <= s.tol_complementarity) {
        status = QpStatus::Solved;
        break;
      }
      if (it >= s.max_iterations) break;
      if (res.dual_norm > s.divergence_threshold * data_scale_ && res.ineq > s.tol_inequality) {
        status = QpStatus::Infeasible;
        break;
      }
      const QpStatus st = iterate(d, s, res.mu, T(0.1) * s.tol_complementarity * res.stat_scale);
      if (st != QpStatus::Solved) {
        status = st;
        break;
      }
    }
    sol.v = v_;
    sol.lam_l = lam_l_;
    sol.lam_u = lam_u_;
    sol.s_l = s_l_;
    sol.s_u = s_u_;
    sol.iterations = it;
    sol.res_stationarity = res.stat;
    sol.res_equality = T(0);
    sol.res_inequality = res.ineq;
    sol.res_complementarity = res.comp;
    if (!(sol.v.allFinite() && sol.lam_l.isFinite().all() && sol.lam_u.isFinite().all() &&
          sol.s_l.isFinite().all() && sol.s_u.isFinite().all())) {
      sol.set_zero();
      status = QpStatus::NonFinite;
    }
    sol.status = status;
    return status;
  }

  int pivot_fallbacks() const { return total_fallbacks_; }

  DenseQpIpm() = default;
  DenseQpIpm(const DenseQpIpm&) = delete;  // M_ views the object's own buffer
  DenseQpIpm& operator=(const DenseQpIpm&) = delete;

 private:
  struct Residuals {
    T stat = T(0), ineq = T(0), comp = T(0), mu = T(0), stat_scale = T(1), dual_norm = T(0);
    bool finite = true;
  };

  // Newton matrix / its in-place upper Cholesky factor U (M = U'U).
  alignas(16) std::array<T, NVs * NVs> M_buf_;
  Eigen::Map<Eigen::Matrix<T, NV, NV>, Eigen::Aligned16> M_{M_buf_.data()};

  // Row data.
  Arr lb_, ub_, ml_, mu_, msl_, msu_, Zl_, Zu_, zl_, zu_;
  Arr rnorm2_;  // squared norms of the rows (1 for box rows)
  int num_pairs_ = 0;
  T data_scale_ = T(1);
  int total_fallbacks_ = 0;

  // Iterate.
  VecV v_;
  Arr t_l_, t_u_, lam_l_, lam_u_, s_l_, s_u_, nu_l_, nu_u_;
  // Residuals and Newton quantities.
  VecV rz_, grad_, dv_;
  Arr row_, rpl_, rpu_, rsl_, rsu_;
  Arr inv_t_l_, inv_t_u_, inv_s_l_, inv_s_u_, inv_lam_l_, inv_lam_u_, inv_nu_l_, inv_nu_u_;
  Arr sig_l_, sig_u_, inv_gam_l_, inv_gam_u_, w_l_, w_u_, rcl_, rcu_, rnl_, rnu_, drow_;
  struct Step {
    Arr t_l, t_u, lam_l, lam_u, s_l, s_u, nu_l, nu_u;
  };
  Step dv_aff_, dvs_;
  VecV dv_aff_v_;

  static bool present_lower(T v) { return v > -kBoundInfinity<T>; }
  static bool present_upper(T v) { return v < kBoundInfinity<T>; }
  static Arr soft_safe(const Arr& mask, const Arr& x) { return (mask > T(0)).select(x, Arr::Ones()); }

  ROCKET_QP_NOINLINE bool validate(const Data& d, const Settings& s) const {
    if (s.max_iterations < 0 || !(s.fraction_to_boundary > T(0) && s.fraction_to_boundary < T(1)) ||
        !(s.mu0 > T(0)) || !(s.regularization >= T(0)) || !(s.min_step >= T(0)) ||
        !(s.warm_start_floor > T(0)) || !(s.warm_start_mu > T(0)) || !(s.divergence_threshold > T(0)))
      return false;
    if (!d.H().allFinite() || !d.C().allFinite() || !d.g.allFinite()) return false;
    auto sides = [](T lo, T hi, bool soft) {
      if (std::isnan(lo) || std::isnan(hi)) return false;
      if (lo >= kBoundInfinity<T> || hi <= -kBoundInfinity<T>) return false;
      return soft || !(present_lower(lo) && present_upper(hi) && lo > hi);
    };
    auto weights = [](T Z, T z, bool on) {
      return !on || (std::isfinite(Z) && std::isfinite(z) && Z >= T(0) && z >= T(0) && (Z > T(0) || z > T(0)));
    };
    for (int i = 0; i < NV; ++i)
      if (!sides(d.lbv(i), d.ubv(i), false)) return false;
    for (int i = 0; i < NC; ++i) {
      const bool soft = d.soft[static_cast<std::size_t>(i)];
      if (d.len[static_cast<std::size_t>(i)] < 0 || d.len[static_cast<std::size_t>(i)] > NV) return false;
      if (!sides(d.lc(i), d.uc(i), soft)) return false;
      if (!weights(d.Zl(i), d.zl(i), soft && present_lower(d.lc(i)))) return false;
      if (!weights(d.Zu(i), d.zu(i), soft && present_upper(d.uc(i)))) return false;
    }
    return true;
  }

  ROCKET_QP_NOINLINE void load(const Data& d) {
    lb_.setZero();
    ub_.setZero();
    ml_.setZero();
    mu_.setZero();
    msl_.setZero();
    msu_.setZero();
    Zl_.setZero();
    Zu_.setZero();
    zl_.setZero();
    zu_.setZero();
    rnorm2_.setOnes();
    for (int i = 0; i < NI; ++i) {
      const bool box = i < NV;
      const int c = i - NV;
      const T lo = box ? d.lbv(i) : d.lc(c), hi = box ? d.ubv(i) : d.uc(c);
      const bool soft = !box && d.soft[static_cast<std::size_t>(c)];
      if (present_lower(lo)) {
        lb_(i) = lo;
        ml_(i) = T(1);
        if (soft) {
          msl_(i) = T(1);
          Zl_(i) = d.Zl(c);
          zl_(i) = d.zl(c);
        }
      }
      if (present_upper(hi)) {
        ub_(i) = hi;
        mu_(i) = T(1);
        if (soft) {
          msu_(i) = T(1);
          Zu_(i) = d.Zu(c);
          zu_(i) = d.zu(c);
        }
      }
      if (!box) rnorm2_(i) = d.C().row(c).squaredNorm();
    }
    num_pairs_ = static_cast<int>(ml_.sum() + mu_.sum() + msl_.sum() + msu_.sum());
    data_scale_ = std::max(T(1), d.g.template lpNorm<Eigen::Infinity>());
  }

  // out = [v; C v]
  void rows(const Data& d, const VecV& v, Arr& out) const {
    out.template head<NV>() = v.array();
    const auto C = d.C();
    for (int i = 0; i < NC; ++i) {
      const int n = d.len[static_cast<std::size_t>(i)];
      out(NV + i) = C.row(i).head(n).dot(v.head(n).transpose());
    }
  }
  // out += [I C'] y
  void add_rows_transpose(const Data& d, const Arr& y, VecV& out) const {
    out += y.template head<NV>().matrix();
    const auto C = d.C();
    for (int i = 0; i < NC; ++i) {
      const int n = d.len[static_cast<std::size_t>(i)];
      if (y(NV + i) != T(0)) out.head(n) += y(NV + i) * C.row(i).head(n).transpose();
    }
  }
  // upper triangle of M += [I C'] diag(sig) [I; C]
  ROCKET_QP_NOINLINE void add_rows_weighted(const Data& d, const Arr& sig) {
    for (int i = 0; i < NV; ++i) M_(i, i) += sig(i);
    const auto C = d.C();
    for (int i = 0; i < NC; ++i) {
      const T si = sig(NV + i);
      if (si == T(0)) continue;
      const int n = d.len[static_cast<std::size_t>(i)];
      for (int j = 0; j < n; ++j) {
        const T a = si * C(i, j);
        if (a != T(0)) M_.col(j).head(j + 1) += a * C.row(i).head(j + 1).transpose();
      }
    }
  }

  // In-place upper Cholesky M = U'U (upper triangle); pivots not > pivot_min replaced as in the
  // Riccati recursion. Returns the number of replaced pivots.
  ROCKET_QP_NOINLINE int cholesky(T pivot_min) {
    int fallbacks = 0;
    for (int j = 0; j < NV; ++j) {
      for (int i = 0; i < j; ++i) M_(i, j) = (M_(i, j) - M_.col(i).head(i).dot(M_.col(j).head(i))) / M_(i, i);
      const T orig = M_(j, j);
      T dj = orig - M_.col(j).head(j).squaredNorm();
      if (!(dj > pivot_min) && !std::isnan(dj)) {
        dj = std::fmax(std::fabs(orig), T(1));
        ++fallbacks;
      }
      M_(j, j) = std::sqrt(dj);
    }
    return fallbacks;
  }
  // x = -(U'U)^{-1} b
  void chol_solve_neg(const VecV& b, VecV& x) const {
    x = -b;
    for (int i = 0; i < NV; ++i) x(i) = (x(i) - M_.col(i).head(i).dot(x.head(i))) / M_(i, i);
    for (int i = NV - 1; i >= 0; --i) {
      x(i) /= M_(i, i);
      x.head(i) -= x(i) * M_.col(i).head(i);
    }
  }
  void newton_matrix_base(const Data& d, const Settings& s) {
    M_ = d.H();
    for (int i = 0; i < NV; ++i) M_(i, i) += s.regularization;
  }

  ROCKET_QP_NOINLINE Residuals compute_residuals(const Data& d) {
    Residuals res;
    VecV term = d.H() * v_;  // H is stored full
    rz_ = term + d.g;
    T stat_scale = std::max({T(1), term.template lpNorm<Eigen::Infinity>(), d.g.template lpNorm<Eigen::Infinity>()});
    term.setZero();
    add_rows_transpose(d, lam_l_ - lam_u_, term);
    rz_ -= term;
    stat_scale = std::max(stat_scale, term.template lpNorm<Eigen::Infinity>());
    const Arr Zsl = Zl_ * s_l_, Zsu = Zu_ * s_u_;
    rsl_ = msl_ * (zl_ + Zsl - lam_l_ - nu_l_);
    rsu_ = msu_ * (zu_ + Zsu - lam_u_ - nu_u_);
    // as OcpQpIpm: the soft-slack rows relative to the slack-penalty terms, the rest to the cost
    // and multiplier terms
    const T soft_scale = std::max({T(1), zl_.abs().maxCoeff(), zu_.abs().maxCoeff(), Zsl.abs().maxCoeff(),
                                   Zsu.abs().maxCoeff(), (msl_ * lam_l_).maxCoeff(), (msu_ * lam_u_).maxCoeff(),
                                   nu_l_.maxCoeff(), nu_u_.maxCoeff()});
    const T rstat = std::max(rz_.template lpNorm<Eigen::Infinity>() / stat_scale,
                             std::max(rsl_.abs().maxCoeff(), rsu_.abs().maxCoeff()) / soft_scale);
    rows(d, v_, row_);
    rpl_ = ml_ * (row_ - lb_ + s_l_ - t_l_);
    rpu_ = mu_ * (ub_ - row_ + s_u_ - t_u_);
    const T sp = std::max({T(1), (ml_.max(mu_) * row_).abs().maxCoeff(), (ml_ * lb_).abs().maxCoeff(),
                           (mu_ * ub_).abs().maxCoeff(), s_l_.maxCoeff(), s_u_.maxCoeff()});
    const Arr cl = lam_l_ * t_l_, cu = lam_u_ * t_u_, nl = nu_l_ * s_l_, nu = nu_u_ * s_u_;
    const T comp = std::max({cl.maxCoeff(), cu.maxCoeff(), nl.maxCoeff(), nu.maxCoeff()});
    res.stat_scale = stat_scale;
    res.stat = rstat;
    res.ineq = std::max(rpl_.abs().maxCoeff(), rpu_.abs().maxCoeff()) / sp;
    res.comp = comp / stat_scale;
    res.mu = num_pairs_ > 0 ? (cl + cu + nl + nu).sum() / static_cast<T>(num_pairs_) : T(0);
    res.dual_norm = std::max({lam_l_.maxCoeff(), lam_u_.maxCoeff(), nu_l_.maxCoeff(), nu_u_.maxCoeff()});
    res.finite = std::isfinite(res.stat) && std::isfinite(res.ineq) && std::isfinite(res.comp) && std::isfinite(res.mu);
    return res;
  }

  // Slacks and multipliers from the primal point (see OcpQpIpm::init_ineq).
  void init_ineq(const Data& d, T floor_t, T floor_l, bool keep_dual) {
    rows(d, v_, row_);
    if (!keep_dual) {
      s_l_ = msl_ * ((lb_ - row_).max(T(0)) + floor_t);
      s_u_ = msu_ * ((row_ - ub_).max(T(0)) + floor_t);
    } else {
      s_l_ = msl_ * s_l_.max(floor_t);
      s_u_ = msu_ * s_u_.max(floor_t);
    }
    t_l_ = (ml_ > T(0)).select((row_ - lb_ + s_l_).max(floor_t), Arr::Ones());
    t_u_ = (mu_ > T(0)).select((ub_ - row_ + s_u_).max(floor_t), Arr::Ones());
    if (!keep_dual) {
      lam_l_ = ml_ * (floor_l / t_l_);
      lam_u_ = mu_ * (floor_l / t_u_);
      nu_l_ = msl_ * (floor_l / soft_safe(msl_, s_l_));
      nu_u_ = msu_ * (floor_l / soft_safe(msu_, s_u_));
    } else {
      lam_l_ = ml_ * lam_l_.max(floor_l / t_l_);
      lam_u_ = mu_ * lam_u_.max(floor_l / t_u_);
      nu_l_ = msl_ * (zl_ + Zl_ * s_l_ - lam_l_).max(floor_l / soft_safe(msl_, s_l_));
      nu_u_ = msu_ * (zu_ + Zu_ * s_u_ - lam_u_).max(floor_l / soft_safe(msu_, s_u_));
    }
  }

  ROCKET_QP_NOINLINE void init_cold(const Data& d, const Settings& s) {
    newton_matrix_base(d, s);
    add_rows_weighted(d, ml_ + mu_);
    grad_ = d.g;
    add_rows_transpose(d, -(ml_ * lb_ + mu_ * ub_), grad_);
    total_fallbacks_ += cholesky(s.regularization);
    chol_solve_neg(grad_, v_);
    if (!v_.allFinite()) v_.setZero();
    lam_l_.setZero();
    lam_u_.setZero();
    nu_l_.setZero();
    nu_u_.setZero();
    init_ineq(d, T(1), s.mu0, false);
    lam_l_.setZero();
    lam_u_.setZero();
    (void)compute_residuals(d);
    Arr force;
    rows(d, rz_, force);
    force = force / rnorm2_.max(std::numeric_limits<T>::min());
    const T acc = (ml_ * force.abs() * t_l_).sum() + (mu_ * force.abs() * t_u_).sum();
    const T mu_init = num_pairs_ > 0 ? std::max(s.mu0, acc / static_cast<T>(num_pairs_)) : s.mu0;
    lam_l_ = ml_ * (mu_init / t_l_);
    lam_u_ = mu_ * (mu_init / t_u_);
    nu_l_ = msl_ * (mu_init / soft_safe(msl_, s_l_));
    nu_u_ = msu_ * (mu_init / soft_safe(msu_, s_u_));
  }

  ROCKET_QP_NOINLINE void init_warm(const Data& d, const Settings& s, const Sol& sol) {
    v_ = sol.v.allFinite() ? sol.v : VecV::Zero();
    auto sanitize = [](const Arr& a) { return a.isFinite().select(a, Arr::Zero()).eval(); };
    lam_l_ = sanitize(sol.lam_l);
    lam_u_ = sanitize(sol.lam_u);
    s_l_ = sanitize(sol.s_l);
    s_u_ = sanitize(sol.s_u);
    init_ineq(d, s.warm_start_floor, s.warm_start_mu * data_scale_, true);
  }

  ROCKET_QP_NOINLINE void factorize(const Data& d, const Settings& s) {
    inv_t_l_ = t_l_.inverse();
    inv_t_u_ = t_u_.inverse();
    inv_s_l_ = msl_ * soft_safe(msl_, s_l_).inverse();
    inv_s_u_ = msu_ * soft_safe(msu_, s_u_).inverse();
    inv_lam_l_ = ml_ * soft_safe(ml_, lam_l_).inverse();
    inv_lam_u_ = mu_ * soft_safe(mu_, lam_u_).inverse();
    inv_nu_l_ = msl_ * soft_safe(msl_, nu_l_).inverse();
    inv_nu_u_ = msu_ * soft_safe(msu_, nu_u_).inverse();
    sig_l_ = lam_l_ * inv_t_l_;
    sig_u_ = lam_u_ * inv_t_u_;
    inv_gam_l_ = (msl_ > T(0)).select(Zl_ + sig_l_ + nu_l_ * inv_s_l_, Arr::Ones()).inverse();
    inv_gam_u_ = (msu_ > T(0)).select(Zu_ + sig_u_ + nu_u_ * inv_s_u_, Arr::Ones()).inverse();
    const Arr sig_eff = sig_l_ * (T(1) - msl_ * sig_l_ * inv_gam_l_) + sig_u_ * (T(1) - msu_ * sig_u_ * inv_gam_u_);
    newton_matrix_base(d, s);
    add_rows_weighted(d, sig_eff);
    total_fallbacks_ += cholesky(s.regularization);
  }

  ROCKET_QP_NOINLINE void solve_newton(const Data& d, Step& st, VecV& dv) {
    const Arr ct_l = rcl_ * inv_t_l_ + sig_l_ * rpl_;
    const Arr ct_u = rcu_ * inv_t_u_ + sig_u_ * rpu_;
    w_l_ = msl_ * (rsl_ + rnl_ * inv_s_l_ + ct_l);
    w_u_ = msu_ * (rsu_ + rnu_ * inv_s_u_ + ct_u);
    const Arr h = (ct_l - sig_l_ * w_l_ * inv_gam_l_) - (ct_u - sig_u_ * w_u_ * inv_gam_u_);
    grad_ = rz_;
    add_rows_transpose(d, h, grad_);
    chol_solve_neg(grad_, dv);
    rows(d, dv, drow_);
    st.s_l = -msl_ * (w_l_ + sig_l_ * drow_) * inv_gam_l_;
    st.s_u = -msu_ * (w_u_ - sig_u_ * drow_) * inv_gam_u_;
    st.t_l = ml_ * (drow_ + st.s_l + rpl_);
    st.t_u = mu_ * (st.s_u + rpu_ - drow_);
    st.lam_l = -(rcl_ + lam_l_ * st.t_l) * inv_t_l_;
    st.lam_u = -(rcu_ + lam_u_ * st.t_u) * inv_t_u_;
    st.nu_l = -(rnl_ + nu_l_ * st.s_l) * inv_s_l_;
    st.nu_u = -(rnu_ + nu_u_ * st.s_u) * inv_s_u_;
  }

  T max_step(const Step& st, const VecV& dv) const {
    const Arr acc = (-st.t_l * inv_t_l_).max(-st.t_u * inv_t_u_).max(-st.lam_l * inv_lam_l_).max(-st.lam_u * inv_lam_u_)
                        .max(-st.s_l * inv_s_l_).max(-st.s_u * inv_s_u_).max(-st.nu_l * inv_nu_l_).max(-st.nu_u * inv_nu_u_);
    const T check = (st.t_l + st.t_u + st.lam_l + st.lam_u + st.s_l + st.s_u + st.nu_l + st.nu_u).sum() + dv.sum();
    const T m = acc.maxCoeff();
    if (!std::isfinite(check) || !std::isfinite(m)) return std::numeric_limits<T>::quiet_NaN();
    return m > T(1) ? T(1) / m : T(1);
  }

  ROCKET_QP_NOINLINE QpStatus iterate(const Data& d, const Settings& s, T mu, T mu_floor) {
    factorize(d, s);
    rcl_ = lam_l_ * t_l_;
    rcu_ = lam_u_ * t_u_;
    rnl_ = nu_l_ * s_l_;
    rnu_ = nu_u_ * s_u_;
    solve_newton(d, dv_aff_, dv_aff_v_);
    const T alpha_aff = max_step(dv_aff_, dv_aff_v_);
    if (std::isnan(alpha_aff)) return QpStatus::NonFinite;
    T sigma = T(0);
    const Step& a = dv_aff_;
    if (num_pairs_ > 0 && mu > T(0)) {
      const T mu_aff = (((lam_l_ + alpha_aff * a.lam_l) * (t_l_ + alpha_aff * a.t_l)).sum() +
                        ((lam_u_ + alpha_aff * a.lam_u) * (t_u_ + alpha_aff * a.t_u)).sum() +
                        ((nu_l_ + alpha_aff * a.nu_l) * (s_l_ + alpha_aff * a.s_l)).sum() +
                        ((nu_u_ + alpha_aff * a.nu_u) * (s_u_ + alpha_aff * a.s_u)).sum()) /
                       static_cast<T>(num_pairs_);
      const T ratio = std::min(std::max(mu_aff / mu, T(0)), T(1));
      sigma = ratio * ratio * ratio;
    }
    const T smu = std::max(sigma * mu, mu_floor);
    rcl_ = ml_ * (lam_l_ * t_l_ + a.lam_l * a.t_l - smu);
    rcu_ = mu_ * (lam_u_ * t_u_ + a.lam_u * a.t_u - smu);
    rnl_ = msl_ * (nu_l_ * s_l_ + a.nu_l * a.s_l - smu);
    rnu_ = msu_ * (nu_u_ * s_u_ + a.nu_u * a.s_u - smu);
    solve_newton(d, dvs_, dv_);
    const T alpha_max = max_step(dvs_, dv_);
    if (std::isnan(alpha_max)) return QpStatus::NonFinite;
    const T alpha = std::min(T(1), s.fraction_to_boundary * alpha_max);
    if (alpha < s.min_step) return QpStatus::MinStep;
    v_ += alpha * dv_;
    t_l_ += alpha * dvs_.t_l;
    t_u_ += alpha * dvs_.t_u;
    lam_l_ += alpha * dvs_.lam_l;
    lam_u_ += alpha * dvs_.lam_u;
    s_l_ += alpha * dvs_.s_l;
    s_u_ += alpha * dvs_.s_u;
    nu_l_ += alpha * dvs_.nu_l;
    nu_u_ += alpha * dvs_.nu_u;
    return QpStatus::Solved;
  }
};

}  // namespace rocket::qp
