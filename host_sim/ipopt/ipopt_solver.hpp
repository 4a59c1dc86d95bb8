// Ipopt reference solution of the discretized landing OCP (host only; Ipopt never links into firmware/).
//
// The NLP is exactly the problem the firmware SQP solves (firmware/mpc/ocp_qp_builder.hpp):
//   variables  u_0, x_1, u_1, x_2, ..., u_{N-1}, x_N (x_0 is data), then one slack s >= 0 per soft side
//   objective  sum_{k=0}^{N} |x_k - x_ref|^2_W_k + sum_{k<N} |u_k - u_ref|^2_R + sum_sides (z s + 0.5 Z s^2)
//              (W_k = diag(state_weight), W_N = diag(terminal_state_weight); the constant x_0 term included,
//              so at the optimum it equals mpc::nlp_objective)
//   subject to F(x_k, u_k) - x_{k+1} = 0            (RK4, Dims::substeps substeps, firmware/model/rk4_integrator.hpp)
//              lbu <= u_k <= ubu                     (hard variable bounds)
//              value(x_k, u_k) + s >= lower bound    (each soft lower side, k = 1..N)
//              value(x_k, u_k) - s <= upper bound    (each soft upper side, k = 1..N; hard sides without s)
// with exact first and second derivatives (rk4_step_with_sensitivities, rk4_step_lagrangian_hessian).
// The public interface carries no Ipopt header; the TNLP lives in landing_tnlp.hpp.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "firmware/model/model_types.hpp"
#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/ocp_model.hpp"
#include "firmware/qp/qp_solution.hpp"

namespace rocket::ipopt {

using Dims = mpc::LandingOcpDims;
inline constexpr int kHorizon = Dims::horizon;
inline constexpr std::size_t kNodes = static_cast<std::size_t>(kHorizon);
using State = mpc::OcpModel<double, Dims>::State;  // OCP state [s; v] (mpc/ocp_model.hpp)
using Input = model::Input<double>;
using StateTrajectory = std::array<State, kNodes + 1>;  // nx x (N+1), node k at t0 + k h; [0] = x0
using InputTrajectory = std::array<Input, kNodes>;      // nu x N, held over interval k

// Ipopt options of the reference solve (docs/verification.md explains the choices).
struct IpoptOptions {
  double tol = 1e-10;                 // Ipopt `tol` (scaled overall NLP error)
  double constr_viol_tol = 1e-10;     // unscaled constraint violation at termination
  double compl_inf_tol = 1e-10;       // unscaled complementarity at termination
  double dual_inf_tol = 1e-6;         // unscaled dual infeasibility (gradients are up to soft_l1 = 1e6)
  int max_iter = 3000;
  int print_level = 0;
  bool warm_start = true;             // small bound_push/bound_frac and mu_init: the guess is near a solution
  double warm_bound_push = 1e-4;      // bound_push and bound_frac on a warm start (Ipopt default 0.01)
  double warm_mu_init = 1e-2;         // mu_init on a warm start (Ipopt default 0.1)
  double bound_relax_factor = 0.0;    // 0: bounds exactly as the SQP's QP has them
  std::string linear_solver = "mumps";
  // [%] MUMPS workspace beyond its own estimate. Ipopt's default, 1000, allocates and frees ten times the
  // estimate at every factorization; Ipopt doubles the value and refactors when MUMPS reports it too small.
  int mumps_mem_percent = 50;
  std::string nlp_scaling_method = "gradient-based";  // Ipopt's default; "none" solves the NLP unscaled
  std::string output_file;            // non-empty: Ipopt's log (file_print_level 5) goes there
};

struct IpoptResult {
  int return_status = 0;            // Ipopt::ApplicationReturnStatus
  std::string status = "unsolved";  // "solved", "max_iterations", ... (to_status_string)
  bool solved = false;              // Solve_Succeeded
  int iterations = 0;
  double objective = 0.0;           // Ipopt's final objective (the NLP objective above)
  double solve_us = 0.0;            // [us] wall time of IpoptApplication::OptimizeTNLP
  double dual_inf = 0.0;            // unscaled final dual infeasibility
  double constr_viol = 0.0;         // unscaled final constraint violation
  double complementarity = 0.0;     // unscaled final complementarity
  double kkt_error = 0.0;           // unscaled overall NLP error
  StateTrajectory x{};              // solution states, x[0] = x0
  InputTrajectory u{};              // solution inputs
  // The solution with its multipliers in the firmware QP's convention (null without a solution).
  std::shared_ptr<const qp::OcpQpSolution<double, Dims::Qp>> multipliers;
};

// Ipopt's optimality test at a point (host_sim/ipopt/nlp_error.hpp has the definitions).
struct NlpError {
  double dual_inf = 0.0;         // unscaled dual infeasibility (max norm)
  double constr_viol = 0.0;      // unscaled constraint violation
  double complementarity = 0.0;  // unscaled complementarity
  double s_d = 1.0;              // Ipopt's multiplier scaling of the dual infeasibility (>= 1; s_max = 100)
  double s_c = 1.0;              // ... of the complementarity
  double error = 0.0;            // Ipopt's scaled NLP error (the quantity `tol` bounds)
  bool passed = false;           // error <= tol and the three unscaled within their *_tol options
};

struct DerivativeTestResult {
  bool ran = false;
  int errors = -1;     // entries the checker flagged (-1: its summary line was not found)
  std::string log;     // Ipopt's output of the run (the checker report)
};

// One Ipopt application (options set once) solving the landing OCP of one configuration from any x0.
class IpoptLandingSolver {
 public:
  explicit IpoptLandingSolver(const mpc::OcpConfig<double>& config, const IpoptOptions& options = {});
  ~IpoptLandingSolver();
  IpoptLandingSolver(const IpoptLandingSolver&) = delete;
  IpoptLandingSolver& operator=(const IpoptLandingSolver&) = delete;

  // Solves from the initial guess (x_guess[0] is ignored: x0 is data). Slacks start at the guess's optimal
  // slacks max(0, violation).
  IpoptResult solve(const State& x0, const StateTrajectory& x_guess, const InputTrajectory& u_guess);

  // Ipopt's termination test (nlp_error.hpp) at the primal point (x, u) with the multipliers m in the
  // firmware QP's convention (qp_solution.hpp; e.g. the SQP's), for the problem instance of the last solve:
  // its x0 (x[0] is not a variable) and the NLP scaling Ipopt computed at its starting point. The soft
  // sides' slacks are mpc::soft_side_test_slack of the point's violations, their bound multipliers
  // z + Z s - lambda (the QP's, from the slack's stationarity). Does not change the stored problem.
  NlpError nlp_error_at(const StateTrajectory& x, const InputTrajectory& u,
                        const qp::OcpQpSolution<double, Dims::Qp>& m);

  // Ipopt's derivative checker (derivative_test = second-order, all entries) at the guess, no iterations.
  // relative_tol: derivative_test_tol; the log is written to `log_file` (required) and read back.
  DerivativeTestResult derivative_test(const State& x0, const StateTrajectory& x_guess,
                                       const InputTrajectory& u_guess, const std::string& log_file,
                                       double relative_tol = 1e-4, double perturbation = 1e-6);

  const mpc::OcpConfig<double>& config() const;
  int variable_count() const;    // Ipopt n
  int constraint_count() const;  // Ipopt m

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Status name of an Ipopt::ApplicationReturnStatus value ("solved", "acceptable", "infeasible", ...).
std::string to_status_string(int application_return_status);

}  // namespace rocket::ipopt
