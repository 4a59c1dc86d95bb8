#pragma once
// Options of the SQP (both modes) and of the QP it calls.

#include <array>

#include "firmware/qp/qp_settings.hpp"

namespace rocket::mpc {

enum class HessianMode : unsigned char {
  GaussNewton,  // cost Hessian only (constant; the RTI default)
  Exact,        // cost Hessian + sum_k Hessian of pi_k' F_k (full mode: near a solution, see exact_below_kkt)
};

// QP settings for the SQP: the IPM defaults, with a warm-start complementarity floor of 100 x the cost
// gradient scale. A shifted primal-dual warm start is often wrong about which constraints are active
// (early in the descent, every tick); starting that far from the boundary keeps the IPM robust and
// costs fewer iterations than a tight floor (reference landing: median 7 per tick against 10 at 1e-2).
template <typename T>
qp::OcpQpSettings<T> sqp_qp_settings() {
  qp::OcpQpSettings<T> s;
  s.warm_start_mu = T(100);
  return s;
}

// How the real-time iteration splits its work between the measurement and the command.
enum class RtiScheme : unsigned char {
  AdvancedStep,  // prepare(x_predicted) linearizes and solves the QP at the predicted state; feedback(x)
                 // corrects that solution to first order for x - x_predicted (one gain, no QP)
  Standard,      // prepare() only linearizes; feedback(x) solves the QP at x
};

template <typename T>
struct SqpSettings {
  static constexpr bool is_double = sizeof(T) >= 8;

  int max_iterations = 50;                              // full mode: SQP iteration cap
  T kkt_tolerance = is_double ? T(1e-8) : T(1e-4);      // full mode: scaled NLP KKT residual
  T armijo = T(1e-4);                                   // sufficient-decrease fraction of the merit
  T backtrack = T(0.5);                                 // step reduction per line-search trial
  int max_backtracks = 20;                              // line-search trials per iteration
  T merit_penalty_margin = T(1.1);                      // L1 merit: weight of each defect >= margin * |its pi|
  HessianMode rti_hessian = HessianMode::GaussNewton;   // Hessian of feedback()
  HessianMode full_hessian = HessianMode::Exact;        // Hessian of solve()
  T exact_below_kkt = T(1e-3);                          // full mode: Gauss-Newton until the KKT residual is below
  int exact_after_iterations = 40;                      // ... or until this many SQP iterations; then exact, with
  T inertia_shift = T(1e-4);                            // ... where its QP is not convex, a diagonal shift of
                                                        // ... this size times the stage cost diagonal
  T inertia_shift_growth = T(10);                       // ... (set_stage_exact_hessian), growing by this factor per attempt,
  int inertia_shift_attempts = 6;                       // ... over this many attempts, then the stage-wise projection
  T newton_qp_inertia_shift = T(1e-4);                  // full mode: the IPM's per-iteration inertia correction in
                                                        // ... the unmodified exact-Hessian QP (qp::OcpQpSettings)
  T full_qp_tolerance = is_double ? T(1e-10) : T(1e-5); // full mode: all four QP tolerances
  T merit_noise = is_double ? T(1e-11) : T(1e-5);       // relative merit change treated as round-off
  T hessian_min_eigenvalue = is_double ? T(1e-8) : T(1e-5);  // projection floor, relative to max(1, |H|)
  qp::OcpQpSettings<T> qp = sqp_qp_settings<T>();                            // settings of every QP solve
  RtiScheme rti_scheme = RtiScheme::AdvancedStep;      // RTI: where the QP is solved (see RtiScheme)
  int rti_qp_max_iterations = 20;                       // RTI: cap of one warm-started QP (the tick's own
                                                        // ... budget, mpc::WorkBudget, bounds all of them)
  T rti_qp_tolerance = is_double ? T(1e-6) : T(1e-5);   // RTI: all four QP tolerances (<= 0: settings.qp's)
  int cold_qp_max_iterations = 200;                     // cap of a cold-started QP (within the budget)
  // Advanced-step feedback: the first-order correction is trusted while every |x_i - x_predicted_i| is
  // within this [m, m, rad, m/s, m/s, rad/s]; beyond, feedback solves the QP at x (a fallback).
  std::array<T, 6> feedback_trust = {T(5), T(5), T(0.1), T(2), T(2), T(0.3)};
};

}  // namespace rocket::mpc
