// The Ipopt TNLP of a fuel-optimal landing problem (fuel_optimal_problem.hpp has the statement) with the
// final time T as a variable. Internal to host_sim/ipopt and its tests: include only where Ipopt's headers
// are wanted.
//
// T enters as one interval length h_k per interval, chained by h_k = h_{k-1} (T = sum_k h_k = N h): every
// defect then depends on its own stage's variables only and the KKT matrix stays banded (a single T couples
// every stage: a dense row and column whose fill-in made each factorization cost about as much as a dense one
// at N = 200). Variable layout (n = 9 N):
//   [9 k + 0 .. 2)   u_k = [F_k, theta_k],  k = 0..N-1
//   [9 k + 2]        h_k [s]
//   [9 k + 3 .. 9)   x_{k+1}
// so [x_k; u_k; h_k] (k >= 1) is the contiguous range from 9 k - 6, in the order [s; u; h]. Constraint rows:
// 6 k + i the defect F(x_k, u_k, h_k)_i - x_{k+1,i} (k = 0..N-1), then h_k - h_{k-1} = 0 (k = 1..N-1), then
// the sink-rate rows of nodes 1..N-1 (if any), then the base-corner rows of nodes 1..N-1 (two per node; one if
// the base has no width). Variable bounds carry the input bounds, the attitude and ground bounds, the
// terminal state and T / N.
//
// Exact derivatives: the RK4 step's [A B] from rk4_step_with_sensitivities and the Hessian of mu' F over
// [s; u] from rk4_step_lagrangian_hessian (firmware/model/rk4_integrator.hpp); the derivatives with respect to
// h (dF/dh, and the h row of the Hessian) from the same rk4_step template on Jets (rk4_interval_derivatives.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include <IpTNLP.hpp>

#include "firmware/model/model_types.hpp"
#include "host_sim/ipopt/fuel_optimal_problem.hpp"

namespace rocket::ipopt {

class FuelOptimalTnlp final : public Ipopt::TNLP {
 public:
  static constexpr int NX = model::kNx;
  static constexpr int NU = model::kNu;
  static constexpr int NZ = model::kNz;

  explicit FuelOptimalTnlp(const FuelOptimalProblem& problem);

  // The starting point (guess.x[0] is ignored: x0 is data); clears the stored solution.
  void set_guess(const FuelOptimalTrajectory& guess);

  int nodes() const { return N_; }
  static constexpr int kStage = NZ + 1;                        // variables per stage: u_k, h_k, x_{k+1}
  static int u_index(int k) { return k * kStage; }             // first variable of u_k, k = 0..N-1
  static int h_index(int k) { return k * kStage + NU; }        // h_k, k = 0..N-1
  static int x_index(int k) { return (k - 1) * kStage + NU + 1; }  // first variable of x_k, k = 1..N
  int n() const { return N_ * kStage; }
  int m() const { return N_ * NX + (N_ - 1) + static_cast<int>(rows_.size()); }

  // The solution stored by finalize_solution (x[0] = x0), whatever Ipopt's status.
  bool has_solution() const { return has_solution_; }
  const FuelOptimalTrajectory& solution() const { return solution_; }
  Ipopt::SolverReturn solver_return() const { return solver_return_; }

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
  // One path row at node k (1..N-1): the height of one base corner, corner_height(x_k, vehicle, side) >= 0
  // (side -1 or +1, nonlinear in alpha), or a row linear in y and one other state,
  //   coefficient_y y + coefficient_other s[other] - offset >= lower, where
  //   sink rate      vy + sink_rate_gain y >= -sink_rate_min
  //   glide slope    glide_slope y - side (x - pad_x) >= -glide_offset           (side -1 and +1)
  //   lateral speed  lateral_speed_gain y - side vx >= -lateral_speed_min        (side -1 and +1)
  enum class RowKind { Corner, SinkRate, GlideSlope, LateralSpeed };
  struct PathRow {
    RowKind kind = RowKind::Corner;
    int node = 0;
    double side = 0.0;
  };
  struct LinearRow {      // the linear rows' terms (not Corner)
    int other = 0;        // index of the state besides y
    double coefficient_y = 0.0;
    double coefficient_other = 0.0;
    double offset = 0.0;  // subtracted from the value
    double lower = 0.0;   // g_l
  };
  LinearRow linear_row(const PathRow& r) const;

  model::State<double> state_at(const Ipopt::Number* v, int k) const;  // x_k (k = 0: x0)
  model::Input<double> input_at(const Ipopt::Number* v, int k) const;  // u_k
  int path_row(std::size_t j) const { return N_ * NX + (N_ - 1) + static_cast<int>(j); }  // row of rows_[j]

  FuelOptimalProblem problem_;
  model::ModelParams<double> params_;
  int N_ = 0;
  std::vector<PathRow> rows_;
  int nnz_jac_ = 0;
  int nnz_hess_ = 0;

  FuelOptimalTrajectory guess_;
  bool has_solution_ = false;
  FuelOptimalTrajectory solution_;
  Ipopt::SolverReturn solver_return_ = Ipopt::UNASSIGNED;
};

}  // namespace rocket::ipopt
