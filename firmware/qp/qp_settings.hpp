#pragma once
// Options of the interior-point QP solver. All tolerances apply to the scaled inf-norm residuals
// defined in docs/qp-solver.md ("Termination").

#include <type_traits>

namespace rocket::qp {

template <typename T>
struct OcpQpSettings {
  static_assert(std::is_floating_point<T>::value, "T must be float or double");
  static constexpr bool is_double = sizeof(T) >= 8;

  int max_iterations = 50;                                  // cap on IPM iterations (>= 0)
  T tol_stationarity = is_double ? T(1e-8) : T(1e-5);       // scaled gradient-of-Lagrangian residual
  T tol_equality = is_double ? T(1e-8) : T(1e-5);           // scaled dynamics residual
  T tol_inequality = is_double ? T(1e-8) : T(1e-5);         // scaled inequality (slack) residual
  T tol_complementarity = is_double ? T(1e-8) : T(1e-6);    // scaled max complementarity product
  T mu0 = T(1e2);                   // cold start: initial complementarity lam*t per side
  T min_step = is_double ? T(1e-10) : T(1e-6);              // step length below which MinStep is returned
  bool warm_start = false;          // start from the solution passed in (primal and dual)
  T regularization = is_double ? T(1e-10) : T(1e-6);        // added to the input block of every stage Hessian
  T fraction_to_boundary = T(0.995);                        // tau in (0,1): step <= tau * distance to boundary
  T warm_start_floor = T(1e-2);     // warm start: slacks t, s raised to >= this
  T warm_start_mu = T(1e-2);        // warm start: every lam*t, nu*s raised to >= this * data scale
  T divergence_threshold = is_double ? T(1e12) : T(1e8);    // Infeasible if scaled multipliers exceed this
  // Nonconvex QPs (an exact-Hessian SQP step; OcpQpIpm only, the dense IPM ignores it): an iteration
  // whose Riccati factorization had to replace pivots is factored again with every stage Hessian's
  // diagonal scaled up by delta (delta |H_ii| added, floored at 1e-6 of the stage's largest |H_ii|);
  // delta starts at max(inertia_shift, a third of the previous iteration's delta) and grows 10x per
  // retry, at most inertia_shift_attempts times (then the last factorization stands, its pivots
  // replaced). The right-hand side is not modified, so the iterates still converge to a KKT point of
  // the QP. 0: off.
  T inertia_shift = T(0);
  int inertia_shift_attempts = 12;

  static OcpQpSettings default_settings() { return OcpQpSettings{}; }
};

template <typename T>
OcpQpSettings<T> default_settings() {
  return OcpQpSettings<T>::default_settings();
}

}  // namespace rocket::qp
