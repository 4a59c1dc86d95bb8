// Ipopt solve of a fuel-optimal landing problem (fuel_optimal_problem.hpp), free final time as an NLP
// variable with exact first and second derivatives (fuel_optimal_tnlp.hpp). The interface carries no Ipopt
// header. Deterministic: one thread, no time limit, no options file.
#pragma once

#include <string>

#include "host_sim/ipopt/fuel_optimal_problem.hpp"
#include "host_sim/ipopt/ipopt_solver.hpp"

namespace rocket::ipopt {

// The options of the fuel-optimal solves (docs/cli.md, `rocketsim optimal`): cold start from the guess.
IpoptOptions fuel_optimal_ipopt_options();

struct FuelOptimalResult {
  std::string problem;             // FuelOptimalProblem::name
  std::string status = "unsolved";  // to_status_string of Ipopt's return ("solved", "max_iterations", ...)
  bool solved = false;             // Solve_Succeeded: only then are fuel_impulse and touchdown_t figures
  int iterations = 0;              // Ipopt iterations (of every attempt, run_fuel_optimal)
  double wall_s = 0.0;             // [s] wall time of the solve (of every attempt)
  int attempts = 0;                // solves from different starts (run_fuel_optimal); 1 for one solve
  std::string start = "guess";     // what the kept solve started from
  double fuel_impulse = 0.0;       // [N s] sum_k h F_k of the final iterate
  double touchdown_t = 0.0;        // [s] T of the final iterate
  double momentum_bound = 0.0;     // [N s] m |(vx_N - vx_0, vy_N - vy_0 + g T)|, <= fuel_impulse when feasible
  double max_defect = 0.0;         // [SI] max |F(x_k, u_k, h) - x_{k+1}| of the final iterate, recomputed
  double min_corner_height = 0.0;  // [m] lowest base corner over nodes 0..N-1 (> 0: no contact before T)
  double constr_viol = 0.0;        // Ipopt's unscaled final constraint violation
  double dual_inf = 0.0;           // unscaled final dual infeasibility
  double kkt_error = 0.0;          // unscaled overall NLP error
  int variables = 0;               // Ipopt n
  int constraints = 0;             // Ipopt m
  FuelOptimalTrajectory trajectory;  // the final iterate (the guess if Ipopt returned none)
};

// Solves `problem` from `guess` (guess.x[0] is ignored).
FuelOptimalResult solve_fuel_optimal(const FuelOptimalProblem& problem, const FuelOptimalTrajectory& guess,
                                     const IpoptOptions& options = fuel_optimal_ipopt_options());

}  // namespace rocket::ipopt
