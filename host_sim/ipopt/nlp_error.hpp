// Ipopt's optimality test at a given primal-dual point of a TNLP, evaluated from the TNLP's own callbacks
// (get_bounds_info, get_starting_point, eval_grad_f, eval_g, eval_jac_g): the test Ipopt's termination
// applies to its iterate (Waechter & Biegler 2006, eq. (5) with mu = 0; Ipopt's `tol` documentation), at a
// point Ipopt did not produce (e.g. the firmware SQP's solution). Internal to host_sim/ipopt and its tests
// (includes Ipopt's headers).
//
// Ipopt's problem: min f(x) s.t. g(x) = g_L for rows with g_L = g_U (c), g_L <= g(x) <= g_U otherwise
// (d(x) = s, d_L <= s <= d_U), x_L <= x <= x_U; bounds beyond +-1e19 are absent (Ipopt's
// nlp_{lower,upper}_bound_inf). At the point, s is d(x) projected onto its bounds, and the bound
// multipliers of s are v_L = max(0, -lambda), v_U = max(0, lambda) (Ipopt: lambda_d = v_U - v_L), so a
// multiplier of the wrong sign shows as dual infeasibility in s; negative z_L, z_U are clipped to 0 the same
// way (their part stays in the x-gradient). Measured (max norms):
//   dual infeasibility   |grad f + J' lambda - z_L + z_U| over x, |lambda_d - v_U + v_L| over s
//   constraint violation |c|, the violation of d_L <= d(x) <= d_U, and of x_L <= x <= x_U (Ipopt's
//                        iterates never leave the x bounds; a point outside counts its distance)
//   complementarity      (x - x_L) z_L, (x_U - x) z_U, (s - d_L) v_L, (d_U - s) v_U (x projected onto its
//                        bounds)
// and the same in Ipopt's scaled problem (nlp_scaling_method "gradient-based": objective factor
// df = min(1, 100 / |grad f(x_start)|_inf), row factors min(1, 100 / |grad g_i(x_start)|_inf), both at
// least 1e-8, at the TNLP's starting point, as Ipopt computes them; "none": all 1), where
//   error = max(dual_inf / s_d, constr_viol, complementarity / s_c)
//   s_d = max(s_max, (|y_c|_1 + |y_d|_1 + |z_L|_1 + |z_U|_1 + |v_L|_1 + |v_U|_1) / (their count)) / s_max
//   s_c = max(s_max, (|z_L|_1 + |z_U|_1 + |v_L|_1 + |v_U|_1) / (their count)) / s_max,   s_max = 100
// with the scaled multipliers (IpoptCalculatedQuantities::ComputeOptimalityErrorScaling). The point passes
// when error <= tol and the unscaled dual infeasibility, constraint violation and complementarity are
// within dual_inf_tol, constr_viol_tol and compl_inf_tol (Ipopt's "Optimal Solution Found").
#pragma once

#include <vector>

#include <IpTNLP.hpp>

#include "host_sim/ipopt/ipopt_solver.hpp"

namespace rocket::ipopt {

// A primal-dual point in Ipopt's TNLP convention: L = f + lambda' g - z_L'(x - x_L) + z_U'(x - x_U).
struct TnlpPoint {
  std::vector<double> x;       // n
  std::vector<double> z_l;     // n, multipliers of x >= x_L (0 where there is no bound)
  std::vector<double> z_u;     // n, multipliers of x <= x_U
  std::vector<double> lambda;  // m, constraint multipliers
};

// Ipopt's test at `p` for the options' tol, dual_inf_tol, constr_viol_tol, compl_inf_tol and
// nlp_scaling_method ("gradient-based" or "none"; any other: error = inf, not passed). Calls only the TNLP's
// const-in-effect callbacks (the problem instance is not changed). A callback that fails or a point of the
// wrong size gives error = inf.
NlpError nlp_error(Ipopt::TNLP& nlp, const TnlpPoint& p, const IpoptOptions& options);

}  // namespace rocket::ipopt
