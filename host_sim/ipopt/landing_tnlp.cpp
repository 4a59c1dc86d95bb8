#include "host_sim/ipopt/landing_tnlp.hpp"

#include <cmath>
#include <limits>

#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"

namespace rocket::ipopt {

namespace {

constexpr double kIpoptInf = 2e19;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19)

bool present(double bound) { return std::isfinite(bound) && std::fabs(bound) < 1e20; }

std::size_t idx(int i) { return static_cast<std::size_t>(i); }

}  // namespace

LandingTnlp::LandingTnlp(const mpc::OcpConfig<double>& config)
    : config_(config), params_(model::model_parameters(config.vehicle)), data_(std::make_unique<QpData>()) {
  mpc::set_constant_terms<double, Dims>(config_, *data_);
  const QpData& d = *data_;
  // Constraint sides of stages 1..N (constraints never act on x_0), in the QP's order.
  for (int k = 1; k <= N; ++k) {
    const std::size_t sk = idx(k);
    for (int i = 0; i < Dims::nbx; ++i) {
      const std::size_t si = idx(i);
      const std::vector<std::pair<int, double>> terms{{x_index(k) + d.idxbx[si], 1.0}};
      if (present(d.lbx[sk][i])) add_side(k, true, d.soft_bx[si], d.lbx[sk][i], d.zl_bx[sk][i], d.Zl_bx[sk][i], terms);
      if (present(d.ubx[sk][i])) add_side(k, false, d.soft_bx[si], d.ubx[sk][i], d.zu_bx[sk][i], d.Zu_bx[sk][i], terms);
    }
    for (int i = 0; i < Dims::ng; ++i) {
      const std::size_t si = idx(i);
      std::vector<std::pair<int, double>> terms;
      for (int j = 0; j < NX; ++j) {
        if (d.C[sk](i, j) != 0.0) terms.emplace_back(x_index(k) + j, d.C[sk](i, j));
      }
      if (k < N) {
        for (int j = 0; j < NU; ++j) {
          if (d.D[sk](i, j) != 0.0) terms.emplace_back(u_index(k) + j, d.D[sk](i, j));
        }
      }
      if (present(d.lg[sk][i])) add_side(k, true, d.soft_g[si], d.lg[sk][i], d.zl_g[sk][i], d.Zl_g[sk][i], terms);
      if (present(d.ug[sk][i])) add_side(k, false, d.soft_g[si], d.ug[sk][i], d.zu_g[sk][i], d.Zu_g[sk][i], terms);
    }
  }
  // Number the slacks after the shooting variables.
  for (ConstraintSide& s : sides_) {
    if (s.soft) s.slack = N * NZ + slack_count_++;
  }
  // Jacobian: dynamics block 0 (B_0, -I), blocks k >= 1 ([A_k B_k], -I), then the side rows.
  nnz_jac_ = NX * NU + NX + (N - 1) * (NX * NZ + NX);
  for (const ConstraintSide& s : sides_) nnz_jac_ += static_cast<int>(s.terms.size()) + (s.soft ? 1 : 0);
  // Hessian (lower triangle): u_0 block, the dense [x_k; u_k] blocks, diag x_N, diag slacks.
  nnz_hess_ = NU * (NU + 1) / 2 + (N - 1) * NZ * (NZ + 1) / 2 + NX + slack_count_;
}

void LandingTnlp::add_side(int stage, bool lower, bool soft, double bound, double l1, double l2,
                           std::vector<std::pair<int, double>> terms) {
  ConstraintSide s;
  s.stage = stage;
  s.lower = lower;
  s.soft = soft;
  s.bound = bound;
  s.l1 = l1;
  s.l2 = l2;
  s.terms = std::move(terms);
  sides_.push_back(std::move(s));
}

void LandingTnlp::set_problem(const State& x0, const StateTrajectory& x_guess, const InputTrajectory& u_guess) {
  x0_ = x0;
  x_guess_ = x_guess;
  x_guess_[0] = x0;
  u_guess_ = u_guess;
  has_solution_ = false;
  solver_return_ = Ipopt::UNASSIGNED;
}

State LandingTnlp::state_at(const Ipopt::Number* v, int k) const {
  if (k == 0) return x0_;
  return Eigen::Map<const State>(v + x_index(k));
}

Input LandingTnlp::input_at(const Ipopt::Number* v, int k) const { return Eigen::Map<const Input>(v + u_index(k)); }

const State& LandingTnlp::weight_at(int k) const {
  return k == N ? config_.terminal_state_weight : config_.state_weight;
}

double LandingTnlp::objective_at(const StateTrajectory& x, const InputTrajectory& u) const {
  return mpc::nlp_objective<double, Dims>(config_, *data_, x, u);
}

bool LandingTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  n = this->n();
  m = this->m();
  nnz_jac_g = nnz_jac_;
  nnz_h_lag = nnz_hess_;
  index_style = C_STYLE;
  return true;
}

bool LandingTnlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                  Ipopt::Number* g_l, Ipopt::Number* g_u) {
  if (n != this->n() || m != this->m()) return false;
  const QpData& d = *data_;
  for (int i = 0; i < n; ++i) {
    x_l[i] = -kIpoptInf;
    x_u[i] = kIpoptInf;
  }
  for (int k = 0; k < N; ++k) {
    for (int j = 0; j < NU; ++j) {
      const double lo = d.lbu[idx(k)][j];
      const double hi = d.ubu[idx(k)][j];
      x_l[u_index(k) + j] = present(lo) ? lo : -kIpoptInf;
      x_u[u_index(k) + j] = present(hi) ? hi : kIpoptInf;
    }
  }
  for (const ConstraintSide& s : sides_) {
    if (s.soft) x_l[s.slack] = 0.0;
  }
  for (int i = 0; i < N * NX; ++i) {
    g_l[i] = 0.0;
    g_u[i] = 0.0;
  }
  for (std::size_t j = 0; j < sides_.size(); ++j) {
    const ConstraintSide& s = sides_[j];
    const int row = N * NX + static_cast<int>(j);
    g_l[row] = s.lower ? s.bound : -kIpoptInf;
    g_u[row] = s.lower ? kIpoptInf : s.bound;
  }
  return true;
}

bool LandingTnlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                     Ipopt::Number* /*z_L*/, Ipopt::Number* /*z_U*/, Ipopt::Index /*m*/,
                                     bool init_lambda, Ipopt::Number* /*lambda*/) {
  if (init_z || init_lambda || !init_x || n != this->n()) return false;  // primal warm start only
  for (int k = 0; k < N; ++k) {
    Eigen::Map<Input>(x + u_index(k)) = u_guess_[idx(k)];
    Eigen::Map<State>(x + x_index(k + 1)) = x_guess_[idx(k + 1)];
  }
  // Slacks: the optimal slack of the guess, max(0, violation).
  for (const ConstraintSide& s : sides_) {
    if (!s.soft) continue;
    double value = 0.0;
    for (const auto& [var, coef] : s.terms) value += coef * x[var];
    x[s.slack] = std::fmax(0.0, s.lower ? s.bound - value : value - s.bound);
  }
  return true;
}

bool LandingTnlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number& obj_value) {
  if (n != this->n()) return false;
  double J = 0.0;
  for (int k = 0; k <= N; ++k) {
    const State e = state_at(x, k) - config_.state_reference;
    J += e.dot(weight_at(k).cwiseProduct(e));
    if (k < N) {
      const Input v = input_at(x, k) - config_.input_reference;
      J += v.dot(config_.input_weight.cwiseProduct(v));
    }
  }
  for (const ConstraintSide& s : sides_) {
    if (!s.soft) continue;
    const double sl = x[s.slack];
    J += sl * (s.l1 + 0.5 * s.l2 * sl);
  }
  obj_value = J;
  return std::isfinite(J);
}

bool LandingTnlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number* grad_f) {
  if (n != this->n()) return false;
  for (int k = 0; k < N; ++k) {
    Eigen::Map<Input>(grad_f + u_index(k)) =
        2.0 * config_.input_weight.cwiseProduct(input_at(x, k) - config_.input_reference);
    Eigen::Map<State>(grad_f + x_index(k + 1)) =
        2.0 * weight_at(k + 1).cwiseProduct(state_at(x, k + 1) - config_.state_reference);
  }
  for (const ConstraintSide& s : sides_) {
    if (s.soft) grad_f[s.slack] = s.l1 + s.l2 * x[s.slack];
  }
  return true;
}

bool LandingTnlp::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index m, Ipopt::Number* g) {
  if (n != this->n() || m != this->m()) return false;
  for (int k = 0; k < N; ++k) {
    const State next = model::rk4_step<Dims::substeps>(state_at(x, k), input_at(x, k), params_, config_.interval);
    Eigen::Map<State>(g + NX * k) = next - state_at(x, k + 1);
  }
  for (std::size_t j = 0; j < sides_.size(); ++j) {
    const ConstraintSide& s = sides_[j];
    double value = 0.0;
    for (const auto& [var, coef] : s.terms) value += coef * x[var];
    if (s.soft) value += s.lower ? x[s.slack] : -x[s.slack];
    g[N * NX + static_cast<int>(j)] = value;
  }
  return true;
}

bool LandingTnlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index m,
                             Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (n != this->n() || m != this->m() || nele_jac != nnz_jac_) return false;
  int e = 0;
  if (values == nullptr) {
    for (int k = 0; k < N; ++k) {
      // d defect_k / d[x_k; u_k] (k = 0: u_0 only), column-major over the block.
      const int first_col = k == 0 ? NX : 0;
      const int base = k == 0 ? u_index(0) - NX : x_index(k);
      for (int c = first_col; c < NZ; ++c) {
        for (int r = 0; r < NX; ++r) {
          iRow[e] = NX * k + r;
          jCol[e] = base + c;
          ++e;
        }
      }
      for (int r = 0; r < NX; ++r) {  // -I on x_{k+1}
        iRow[e] = NX * k + r;
        jCol[e] = x_index(k + 1) + r;
        ++e;
      }
    }
    for (std::size_t j = 0; j < sides_.size(); ++j) {
      const ConstraintSide& s = sides_[j];
      const int row = N * NX + static_cast<int>(j);
      for (const auto& term : s.terms) {
        iRow[e] = row;
        jCol[e] = term.first;
        ++e;
      }
      if (s.soft) {
        iRow[e] = row;
        jCol[e] = s.slack;
        ++e;
      }
    }
    return e == nnz_jac_;
  }
  for (int k = 0; k < N; ++k) {
    State next;
    model::StateInputJacobian<double> AB;  // nx x nz, d F / d[x_k; u_k]
    model::rk4_step_with_sensitivities<Dims::substeps>(state_at(x, k), input_at(x, k), params_, config_.interval,
                                                       next, AB);
    const int first_col = k == 0 ? NX : 0;
    for (int c = first_col; c < NZ; ++c) {
      for (int r = 0; r < NX; ++r) values[e++] = AB(r, c);
    }
    for (int r = 0; r < NX; ++r) values[e++] = -1.0;
  }
  for (const ConstraintSide& s : sides_) {
    for (const auto& term : s.terms) values[e++] = term.second;
    if (s.soft) values[e++] = s.lower ? 1.0 : -1.0;
  }
  return e == nnz_jac_;
}

bool LandingTnlp::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number obj_factor,
                         Ipopt::Index m, const Ipopt::Number* lambda, bool /*new_lambda*/, Ipopt::Index nele_hess,
                         Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (n != this->n() || m != this->m() || nele_hess != nnz_hess_) return false;
  int e = 0;
  if (values == nullptr) {
    for (int r = 0; r < NU; ++r) {  // u_0 block
      for (int c = 0; c <= r; ++c) {
        iRow[e] = u_index(0) + r;
        jCol[e] = u_index(0) + c;
        ++e;
      }
    }
    for (int k = 1; k < N; ++k) {  // [x_k; u_k] blocks
      for (int r = 0; r < NZ; ++r) {
        for (int c = 0; c <= r; ++c) {
          iRow[e] = x_index(k) + r;
          jCol[e] = x_index(k) + c;
          ++e;
        }
      }
    }
    for (int r = 0; r < NX; ++r) {  // x_N
      iRow[e] = x_index(N) + r;
      jCol[e] = x_index(N) + r;
      ++e;
    }
    for (const ConstraintSide& s : sides_) {
      if (!s.soft) continue;
      iRow[e] = s.slack;
      jCol[e] = s.slack;
      ++e;
    }
    return e == nnz_hess_;
  }
  const Input two_r = 2.0 * config_.input_weight;
  for (int k = 0; k < N; ++k) {
    // Hessian of lambda_k' F(x_k, u_k) over z = [x_k; u_k], plus the cost's diagonal.
    const State mu = Eigen::Map<const State>(lambda + NX * k);
    model::StateInputHessian<double> H;  // nz x nz
    model::rk4_step_lagrangian_hessian<Dims::substeps>(state_at(x, k), input_at(x, k), params_, config_.interval, mu,
                                                       H);
    for (int j = 0; j < NU; ++j) H(NX + j, NX + j) += obj_factor * two_r[j];
    if (k == 0) {
      for (int r = 0; r < NU; ++r) {
        for (int c = 0; c <= r; ++c) values[e++] = H(NX + r, NX + c);
      }
      continue;
    }
    for (int j = 0; j < NX; ++j) H(j, j) += obj_factor * 2.0 * weight_at(k)[j];
    for (int r = 0; r < NZ; ++r) {
      for (int c = 0; c <= r; ++c) values[e++] = H(r, c);
    }
  }
  for (int r = 0; r < NX; ++r) values[e++] = obj_factor * 2.0 * config_.terminal_state_weight[r];
  for (const ConstraintSide& s : sides_) {
    if (s.soft) values[e++] = obj_factor * s.l2;
  }
  return e == nnz_hess_;
}

void LandingTnlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                    const Ipopt::Number* /*z_L*/, const Ipopt::Number* /*z_U*/, Ipopt::Index /*m*/,
                                    const Ipopt::Number* /*g*/, const Ipopt::Number* /*lambda*/,
                                    Ipopt::Number obj_value, const Ipopt::IpoptData* /*ip_data*/,
                                    Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  solver_return_ = status;
  if (n != this->n() || x == nullptr) return;
  x_sol_[0] = x0_;
  for (int k = 0; k < N; ++k) {
    u_sol_[idx(k)] = input_at(x, k);
    x_sol_[idx(k + 1)] = state_at(x, k + 1);
  }
  obj_sol_ = obj_value;
  has_solution_ = true;
}

}  // namespace rocket::ipopt
