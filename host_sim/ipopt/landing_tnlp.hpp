// The Ipopt TNLP of the discretized landing OCP (see ipopt_solver.hpp for the problem statement).
// Internal to host_sim/ipopt: include only where Ipopt's headers are wanted (they need exceptions).
//
// Variable layout (n = N (nx + nu) + number of slacks):
//   [k (nu + nx) + 0 .. nu)        u_k,      k = 0..N-1
//   [k (nu + nx) + nu .. nu + nx)  x_{k+1}
//   [N (nu + nx) + j]              slack of soft side j
// so [x_k; u_k] (k >= 1) is the contiguous range starting at (k-1)(nu + nx) + nu, in the model's z = [s; u]
// order. Constraint rows: 6 k + i the dynamics defect F(x_k, u_k)_i - x_{k+1,i} (k = 0..N-1), then one row
// per constraint side (soft or hard) of stages 1..N.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <IpTNLP.hpp>

#include "firmware/mpc/ocp_qp_builder.hpp"
#include "firmware/qp/qp_data.hpp"
#include "host_sim/ipopt/ipopt_solver.hpp"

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
  std::vector<std::pair<int, double>> terms;  // (variable index, coefficient)
};

class LandingTnlp final : public Ipopt::TNLP {
 public:
  using QpData = qp::OcpQpData<double, Dims::Qp>;
  static constexpr int NX = Dims::nx;
  static constexpr int NU = Dims::nu;
  static constexpr int NZ = NX + NU;
  static constexpr int N = Dims::horizon;

  explicit LandingTnlp(const mpc::OcpConfig<double>& config);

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
  const State& weight_at(int k) const;                  // diag of the stage (k < N) or terminal state weight
  void add_side(int stage, bool lower, bool soft, double bound, double l1, double l2,
                std::vector<std::pair<int, double>> terms);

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
  Ipopt::SolverReturn solver_return_ = Ipopt::UNASSIGNED;
};

}  // namespace rocket::ipopt
