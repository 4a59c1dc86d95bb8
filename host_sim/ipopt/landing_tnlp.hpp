// The Ipopt TNLP of the discretized landing OCP (see ipopt_solver.hpp for the problem statement), for any
// horizon D::horizon (the shipped one is Dims; tests also build short ones, e.g. for Ipopt's derivative
// checker, whose cost grows with n^2 m). Internal to host_sim/ipopt and its tests: include only where
// Ipopt's headers are wanted (they need exceptions).
//
// Variable layout (n = N (nx + nu) + number of slacks):
//   [k (nu + nx) + 0 .. nu)        u_k,      k = 0..N-1
//   [k (nu + nx) + nu .. nu + nx)  x_{k+1}
//   [N (nu + nx) + j]              slack of soft side j
// so [x_k; u_k] (k >= 1) is the contiguous range starting at (k-1)(nu + nx) + nu, in the model's z = [s; u]
// order. Constraint rows: 6 k + i the dynamics defect F(x_k, u_k)_i - x_{k+1,i} (k = 0..N-1), then one row
// per constraint side (soft or hard) of stages 1..N.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <IpTNLP.hpp>

#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "firmware/mpc/ocp_kkt.hpp"
#include "firmware/mpc/ocp_model.hpp"
#include "firmware/mpc/ocp_qp_builder.hpp"
#include "firmware/qp/qp_data.hpp"
#include "host_sim/ipopt/ipopt_solver.hpp"
#include "host_sim/ipopt/nlp_error.hpp"

namespace rocket::ipopt {

// One side of a state bound or general row of stage k (k = 1..N): value = sum coef * var.
struct ConstraintSide {
  int stage = 0;
  bool lower = true;   // value + s >= bound (lower) or value - s <= bound (upper)
  bool soft = true;    // has a slack variable
  double bound = 0.0;
  double l1 = 0.0;     // z: linear slack weight
  double l2 = 0.0;     // Z: quadratic slack weight
  int slack = -1;      // variable index of the slack (-1: hard side)
  bool state_bound = true;  // a state bound (QP idxbx entry `index`) or a general row (QP row `index`)
  int index = 0;
  // The descent-rate row (general row 0) has one side per enabled piece (mpc::DescentPiece; the QP holds the
  // piece of the node's height, ocp_qp_builder.hpp), -1 on every other side.
  int piece = -1;
  std::vector<std::pair<int, double>> terms;  // (variable index, coefficient)
};

template <typename D>
class OcpTnlp final : public Ipopt::TNLP {
 public:
  using QpData = qp::OcpQpData<double, typename D::Qp>;
  using Model = mpc::OcpModel<double, D>;
  using State = typename Model::State;  // OCP state (mpc/ocp_model.hpp)
  static constexpr int NX = D::nx;
  static constexpr int NU = D::nu;
  static constexpr int NZ = NX + NU;
  static constexpr int N = D::horizon;
  using StateTrajectory = std::array<State, static_cast<std::size_t>(N) + 1>;  // nx x (N+1); [0] = x0
  using InputTrajectory = std::array<Input, static_cast<std::size_t>(N)>;      // nu x N

  explicit OcpTnlp(const mpc::OcpConfig<double>& config);

  // Problem instance: x0 (data) and the initial guess; clears the stored solution.
  void set_problem(const State& x0, const StateTrajectory& x_guess, const InputTrajectory& u_guess);

  static int u_index(int k) { return k * NZ; }             // first variable of u_k, k = 0..N-1
  static int x_index(int k) { return (k - 1) * NZ + NU; }  // first variable of x_k, k = 1..N
  int n() const { return N * NZ + slack_count_; }
  int m() const { return N * NX + static_cast<int>(sides_.size()); }
  const std::vector<ConstraintSide>& sides() const { return sides_; }
  const QpData& qp_data() const { return *data_; }

  // The solution stored by finalize_solution (x[0] = x0).
  bool has_solution() const { return has_solution_; }
  const StateTrajectory& solution_states() const { return x_sol_; }
  const InputTrajectory& solution_inputs() const { return u_sol_; }
  double solution_objective() const { return obj_sol_; }
  // The solution's multipliers in the firmware QP's convention (qp_solution.hpp: pi of the dynamics,
  // inequality multipliers >= 0); the primal part is the solution. Needs has_solution().
  void solution_multipliers(qp::OcpQpSolution<double, typename D::Qp>& m) const;
  // The solution as Ipopt returned it (variables with slacks, z_L, z_U, lambda). Needs has_solution().
  void solution_point(TnlpPoint& p) const;
  // The TNLP point of a primal point (x, u) (x[0] is not a variable) with multipliers m in the QP's
  // convention: the inverse of solution_multipliers. Soft sides' slacks: mpc::soft_side_test_slack (the
  // violation, or 0 at the kink of the exact penalty); their bound multipliers: z + Z s - lambda, from the
  // slack's stationarity.
  void point_from(const StateTrajectory& x, const InputTrajectory& u,
                  const qp::OcpQpSolution<double, typename D::Qp>& m, TnlpPoint& p) const;
  Ipopt::SolverReturn solver_return() const { return solver_return_; }

  // NLP objective at a primal point (the same function Ipopt minimizes, slacks at their optimum).
  double objective_at(const StateTrajectory& x, const InputTrajectory& u) const;

  // Ipopt::TNLP
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  State state_at(const Ipopt::Number* v, int k) const;  // x_k (k = 0: x0)
  Input input_at(const Ipopt::Number* v, int k) const;  // u_k
  void add_side(int stage, bool lower, bool soft, double bound, double l1, double l2,
                std::vector<std::pair<int, double>> terms, bool state_bound, int index);

  mpc::OcpConfig<double> config_;
  model::ModelParams<double> params_;
  std::unique_ptr<QpData> data_;  // constraint layout and bounds, from set_constant_terms
  std::vector<ConstraintSide> sides_;
  int slack_count_ = 0;
  int nnz_jac_ = 0;
  int nnz_hess_ = 0;

  State x0_ = State::Zero();
  StateTrajectory x_guess_{};
  InputTrajectory u_guess_{};

  bool has_solution_ = false;
  StateTrajectory x_sol_{};
  InputTrajectory u_sol_{};
  double obj_sol_ = 0.0;
  std::vector<double> x_raw_sol_;   // n, Ipopt's variables (with the slacks)
  std::vector<double> lambda_sol_;  // m, Ipopt's constraint multipliers (L = f + lambda' g)
  std::vector<double> z_l_sol_;     // n, lower variable-bound multipliers
  std::vector<double> z_u_sol_;     // n, upper variable-bound multipliers
  Ipopt::SolverReturn solver_return_ = Ipopt::UNASSIGNED;
};


namespace tnlp_detail {

constexpr double kIpoptInf = 2e19;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19)

inline bool present(double bound) { return std::isfinite(bound) && std::fabs(bound) < 1e20; }

inline std::size_t idx(int i) { return static_cast<std::size_t>(i); }

}  // namespace tnlp_detail

template <typename D>
OcpTnlp<D>::OcpTnlp(const mpc::OcpConfig<double>& config)
    : config_(config), params_(model::model_parameters(config.vehicle)), data_(std::make_unique<QpData>()) {
  mpc::set_constant_terms<double, D>(config_, *data_);
  const QpData& d = *data_;
  // Constraint sides of stages 1..N (constraints never act on x_0), in the QP's order.
  for (int k = 1; k <= N; ++k) {
    const std::size_t sk = tnlp_detail::idx(k);
    for (int i = 0; i < D::nbx; ++i) {
      const std::size_t si = tnlp_detail::idx(i);
      const std::vector<std::pair<int, double>> terms{{x_index(k) + d.idxbx[si], 1.0}};
      if (tnlp_detail::present(d.lbx[sk][i])) add_side(k, true, d.soft_bx[si], d.lbx[sk][i], d.zl_bx[sk][i], d.Zl_bx[sk][i], terms, true, i);
      if (tnlp_detail::present(d.ubx[sk][i])) add_side(k, false, d.soft_bx[si], d.ubx[sk][i], d.zu_bx[sk][i], d.Zu_bx[sk][i], terms, true, i);
    }
    for (int i = 0; i < D::ng; ++i) {
      const std::size_t si = tnlp_detail::idx(i);
      if (D::ng >= 3 && i == 0) {  // the descent-rate row: every enabled piece, each a linear side of its own
        for (const mpc::DescentPiece p : mpc::kDescentPieces) {
          const mpc::DescentRow<double> r = mpc::descent_row(config_, p);
          if (!r.enabled) continue;
          std::vector<std::pair<int, double>> terms{{x_index(k) + gen::kVy, 1.0}};
          if (r.gain != 0.0) terms.emplace_back(x_index(k) + gen::kY, r.gain);
          add_side(k, true, d.soft_g[si], -r.min, r.l1, r.l2, std::move(terms), false, i);
          sides_.back().piece = static_cast<int>(p);
        }
        continue;
      }
      std::vector<std::pair<int, double>> terms;
      for (int j = 0; j < NX; ++j) {
        if (d.C[sk](i, j) != 0.0) terms.emplace_back(x_index(k) + j, d.C[sk](i, j));
      }
      if (k < N) {
        for (int j = 0; j < NU; ++j) {
          if (d.D[sk](i, j) != 0.0) terms.emplace_back(u_index(k) + j, d.D[sk](i, j));
        }
      }
      if (tnlp_detail::present(d.lg[sk][i])) add_side(k, true, d.soft_g[si], d.lg[sk][i], d.zl_g[sk][i], d.Zl_g[sk][i], terms, false, i);
      if (tnlp_detail::present(d.ug[sk][i])) add_side(k, false, d.soft_g[si], d.ug[sk][i], d.zu_g[sk][i], d.Zu_g[sk][i], terms, false, i);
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

template <typename D>
void OcpTnlp<D>::add_side(int stage, bool lower, bool soft, double bound, double l1, double l2,
                          std::vector<std::pair<int, double>> terms, bool state_bound, int index) {
  ConstraintSide s;
  s.stage = stage;
  s.lower = lower;
  s.soft = soft;
  s.bound = bound;
  s.l1 = l1;
  s.l2 = l2;
  s.terms = std::move(terms);
  s.state_bound = state_bound;
  s.index = index;
  sides_.push_back(std::move(s));
}

template <typename D>
void OcpTnlp<D>::set_problem(const State& x0, const StateTrajectory& x_guess, const InputTrajectory& u_guess) {
  x0_ = x0;
  x_guess_ = x_guess;
  x_guess_[0] = x0;
  u_guess_ = u_guess;
  has_solution_ = false;
  solver_return_ = Ipopt::UNASSIGNED;
}

template <typename D>
typename OcpTnlp<D>::State OcpTnlp<D>::state_at(const Ipopt::Number* v, int k) const {
  if (k == 0) return x0_;
  return Eigen::Map<const State>(v + x_index(k));
}

template <typename D>
Input OcpTnlp<D>::input_at(const Ipopt::Number* v, int k) const { return Eigen::Map<const Input>(v + u_index(k)); }

template <typename D>
double OcpTnlp<D>::objective_at(const StateTrajectory& x, const InputTrajectory& u) const {
  return mpc::nlp_objective<double, D>(config_, *data_, x, u);  // both descent-rate pieces, as the sides
}

template <typename D>
bool OcpTnlp<D>::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  n = this->n();
  m = this->m();
  nnz_jac_g = nnz_jac_;
  nnz_h_lag = nnz_hess_;
  index_style = C_STYLE;
  return true;
}

template <typename D>
bool OcpTnlp<D>::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                  Ipopt::Number* g_l, Ipopt::Number* g_u) {
  if (n != this->n() || m != this->m()) return false;
  const QpData& d = *data_;
  for (int i = 0; i < n; ++i) {
    x_l[i] = -tnlp_detail::kIpoptInf;
    x_u[i] = tnlp_detail::kIpoptInf;
  }
  for (int k = 0; k < N; ++k) {
    for (int j = 0; j < NU; ++j) {
      const double lo = d.lbu[tnlp_detail::idx(k)][j];
      const double hi = d.ubu[tnlp_detail::idx(k)][j];
      x_l[u_index(k) + j] = tnlp_detail::present(lo) ? lo : -tnlp_detail::kIpoptInf;
      x_u[u_index(k) + j] = tnlp_detail::present(hi) ? hi : tnlp_detail::kIpoptInf;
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
    g_l[row] = s.lower ? s.bound : -tnlp_detail::kIpoptInf;
    g_u[row] = s.lower ? tnlp_detail::kIpoptInf : s.bound;
  }
  return true;
}

template <typename D>
bool OcpTnlp<D>::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                     Ipopt::Number* /*z_L*/, Ipopt::Number* /*z_U*/, Ipopt::Index /*m*/,
                                     bool init_lambda, Ipopt::Number* /*lambda*/) {
  if (init_z || init_lambda || !init_x || n != this->n()) return false;  // primal warm start only
  for (int k = 0; k < N; ++k) {
    Eigen::Map<Input>(x + u_index(k)) = u_guess_[tnlp_detail::idx(k)];
    Eigen::Map<State>(x + x_index(k + 1)) = x_guess_[tnlp_detail::idx(k + 1)];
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

template <typename D>
bool OcpTnlp<D>::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number& obj_value) {
  if (n != this->n()) return false;
  StateTrajectory xs;
  InputTrajectory us;
  for (int k = 0; k <= N; ++k) {
    xs[tnlp_detail::idx(k)] = state_at(x, k);
    if (k < N) us[tnlp_detail::idx(k)] = input_at(x, k);
  }
  double J = mpc::formulation_cost<double, D>(config_, xs, us);
  for (const ConstraintSide& s : sides_) {
    if (!s.soft) continue;
    const double sl = x[s.slack];
    J += sl * (s.l1 + 0.5 * s.l2 * sl);
  }
  obj_value = J;
  return std::isfinite(J);
}

template <typename D>
bool OcpTnlp<D>::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number* grad_f) {
  if (n != this->n()) return false;
  // The cost is quadratic: its gradient is that of the QP data's stage costs (mpc::set_stage_cost).
  const QpData& d = *data_;
  for (int k = 0; k <= N; ++k) {
    const std::size_t sk = tnlp_detail::idx(k);
    const State xk = state_at(x, k);
    if (k < N) {
      const Input uk = input_at(x, k);
      Eigen::Map<Input>(grad_f + u_index(k)) = d.R[sk] * uk + d.S[sk] * xk + d.r[sk];
    }
    if (k > 0) {
      State gx = d.Q[sk] * xk + d.q[sk];
      if (k < N) gx += d.S[sk].transpose() * input_at(x, k);
      Eigen::Map<State>(grad_f + x_index(k)) = gx;
    }
  }
  for (const ConstraintSide& s : sides_) {
    if (s.soft) grad_f[s.slack] = s.l1 + s.l2 * x[s.slack];
  }
  return true;
}

template <typename D>
bool OcpTnlp<D>::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index m, Ipopt::Number* g) {
  if (n != this->n() || m != this->m()) return false;
  for (int k = 0; k < N; ++k) {
    const State next = Model::template step<D::substeps>(state_at(x, k), input_at(x, k), params_, config_.interval);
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

template <typename D>
bool OcpTnlp<D>::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index m,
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
    Eigen::Matrix<double, NX, NZ> AB;  // nx x nz, d F / d[x_k; u_k]
    typename Model::StateJacobian A;
    typename Model::InputJacobian B;
    Model::template step_with_sensitivities<D::substeps>(state_at(x, k), input_at(x, k), params_, config_.interval,
                                                         next, A, B);
    AB << A, B;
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

template <typename D>
bool OcpTnlp<D>::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number obj_factor,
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
  const QpData& d = *data_;
  for (int k = 0; k < N; ++k) {
    // Hessian of lambda_k' F(x_k, u_k) over z = [x_k; u_k], plus the cost's (the QP data's stage cost).
    const std::size_t sk = tnlp_detail::idx(k);
    const State mu = Eigen::Map<const State>(lambda + NX * k);
    typename Model::StateInputHessian H;  // nz x nz
    Model::template lagrangian_hessian<D::substeps>(state_at(x, k), input_at(x, k), params_, config_.interval, mu, H);
    H.template bottomRightCorner<NU, NU>() += obj_factor * d.R[sk];
    if (k == 0) {
      for (int r = 0; r < NU; ++r) {
        for (int c = 0; c <= r; ++c) values[e++] = H(NX + r, NX + c);
      }
      continue;
    }
    H.template topLeftCorner<NX, NX>() += obj_factor * d.Q[sk];
    H.template bottomLeftCorner<NU, NX>() += obj_factor * d.S[sk];
    H.template topRightCorner<NX, NU>() += obj_factor * d.S[sk].transpose();
    for (int r = 0; r < NZ; ++r) {
      for (int c = 0; c <= r; ++c) values[e++] = H(r, c);
    }
  }
  // x_N: the terminal cost's Hessian is diagonal (no input, no cross term).
  for (int r = 0; r < NX; ++r) values[e++] = obj_factor * d.Q[tnlp_detail::idx(N)](r, r);
  for (const ConstraintSide& s : sides_) {
    if (s.soft) values[e++] = obj_factor * s.l2;
  }
  return e == nnz_hess_;
}

template <typename D>
void OcpTnlp<D>::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                    const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                    const Ipopt::Number* /*g*/, const Ipopt::Number* lambda,
                                    Ipopt::Number obj_value, const Ipopt::IpoptData* /*ip_data*/,
                                    Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  solver_return_ = status;
  if (n != this->n() || x == nullptr) return;
  x_sol_[0] = x0_;
  for (int k = 0; k < N; ++k) {
    u_sol_[tnlp_detail::idx(k)] = input_at(x, k);
    x_sol_[tnlp_detail::idx(k + 1)] = state_at(x, k + 1);
  }
  obj_sol_ = obj_value;
  x_raw_sol_.assign(x, x + n);
  lambda_sol_.assign(lambda, lambda + m);
  z_l_sol_.assign(z_L, z_L + n);
  z_u_sol_.assign(z_U, z_U + n);
  has_solution_ = true;
}

template <typename D>
void OcpTnlp<D>::solution_multipliers(qp::OcpQpSolution<double, typename D::Qp>& m) const {
  m.set_zero();
  m.x = x_sol_;
  m.u = u_sol_;
  if (!has_solution_ || static_cast<int>(lambda_sol_.size()) != this->m()) return;
  for (int k = 0; k < N; ++k) {
    const std::size_t sk = tnlp_detail::idx(k);
    // Both Lagrangians carry + multiplier' (F(x_k, u_k) - x_{k+1}).
    m.pi[sk] = Eigen::Map<const State>(lambda_sol_.data() + NX * k);
    for (int j = 0; j < NU; ++j) {
      m.lam_lbu[sk][j] = z_l_sol_[tnlp_detail::idx(u_index(k) + j)];
      m.lam_ubu[sk][j] = z_u_sol_[tnlp_detail::idx(u_index(k) + j)];
    }
  }
  // Ipopt: L = f + lambda' g, so an active lower side has lambda <= 0 and an active upper side
  // lambda >= 0; the QP's multipliers are >= 0 on both (qp_solution.hpp).
  for (std::size_t j = 0; j < sides_.size(); ++j) {
    const ConstraintSide& s = sides_[j];
    const double lam = lambda_sol_[tnlp_detail::idx(N * NX) + j];
    const double v = s.lower ? -lam : lam;
    const std::size_t sk = tnlp_detail::idx(s.stage);
    if (s.state_bound) {
      (s.lower ? m.lam_lbx : m.lam_ubx)[sk][s.index] = v;
    } else {
      (s.lower ? m.lam_lg : m.lam_ug)[sk][s.index] += v;  // the descent-rate row: the sum over its pieces
    }
  }
}

template <typename D>
void OcpTnlp<D>::solution_point(TnlpPoint& p) const {
  p.x = x_raw_sol_;
  p.z_l = z_l_sol_;
  p.z_u = z_u_sol_;
  p.lambda = lambda_sol_;
}

template <typename D>
void OcpTnlp<D>::point_from(const StateTrajectory& x, const InputTrajectory& u,
                            const qp::OcpQpSolution<double, typename D::Qp>& m, TnlpPoint& p) const {
  p.x.assign(tnlp_detail::idx(n()), 0.0);
  p.z_l.assign(tnlp_detail::idx(n()), 0.0);
  p.z_u.assign(tnlp_detail::idx(n()), 0.0);
  p.lambda.assign(tnlp_detail::idx(this->m()), 0.0);
  for (int k = 0; k < N; ++k) {
    const std::size_t sk = tnlp_detail::idx(k);
    Eigen::Map<Input>(p.x.data() + u_index(k)) = u[sk];
    Eigen::Map<State>(p.x.data() + x_index(k + 1)) = x[sk + 1];
    Eigen::Map<State>(p.lambda.data() + NX * k) = m.pi[sk];  // both: + multiplier' (F(x_k, u_k) - x_{k+1})
    Eigen::Map<Input>(p.z_l.data() + u_index(k)) = m.lam_lbu[sk];
    Eigen::Map<Input>(p.z_u.data() + u_index(k)) = m.lam_ubu[sk];
  }
  // Sides: the QP's multiplier (>= 0) is -lambda on a lower side, lambda on an upper side (as in
  // solution_multipliers).
  for (std::size_t j = 0; j < sides_.size(); ++j) {
    const ConstraintSide& s = sides_[j];
    const std::size_t sk = tnlp_detail::idx(s.stage);
    double lam = s.state_bound ? (s.lower ? m.lam_lbx : m.lam_ubx)[sk][s.index]
                               : (s.lower ? m.lam_lg : m.lam_ug)[sk][s.index];
    // The descent-rate row's multiplier belongs to the piece the QP holds at this node's height.
    if (s.piece >= 0 && s.piece != static_cast<int>(mpc::descent_piece_at(config_, x[sk][gen::kY]))) lam = 0.0;
    p.lambda[tnlp_detail::idx(N * NX) + j] = s.lower ? -lam : lam;
    if (!s.soft) continue;
    double value = 0.0;
    for (const auto& [var, coef] : s.terms) value += coef * p.x[tnlp_detail::idx(var)];
    // The slack that makes this primal point best in Ipopt's test: the rule of the SQP's own test.
    const double violation = std::fmax(0.0, s.lower ? s.bound - value : value - s.bound);
    const double slack = mpc::soft_side_test_slack(violation, lam, s.l1, s.l2);
    p.x[tnlp_detail::idx(s.slack)] = slack;
    p.z_l[tnlp_detail::idx(s.slack)] = s.l1 + s.l2 * slack - lam;
  }
}

using LandingTnlp = OcpTnlp<Dims>;  // the shipped horizon
extern template class OcpTnlp<Dims>;

}  // namespace rocket::ipopt
