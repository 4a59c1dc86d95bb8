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
// gradient scale (the full mode's QPs; the real-time iteration chooses its own warm start, see
// SqpSettings::rti_close_start_after). Between full-SQP iterations the active set moves; starting far from
// the boundary keeps those QPs robust.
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
  T kkt_stall_ratio = T(0.5);                           // full mode: a KKT residual above this times the last one
  T stalled_qp_tolerance = is_double ? T(1e-14) : T(1e-5);  // ... tightens the next QPs, the factor stopping at
                                                        // ... this / full_qp_tolerance (float: off, full_qp_tolerance
                                                        // ... is near its precision already)
  int max_second_order_corrections = 4;                 // full mode without a budget (pre-flight): where the full
                                                        // ... step is rejected and raises the defects, at most this
                                                        // ... many corrections (0: off; SqpSolver::line_search),
  T second_order_defect_cut = T(0.99);                  // ... each to cut them by this factor
  T merit_noise = is_double ? T(1e-11) : T(1e-5);       // relative merit change treated as round-off
  T hessian_min_eigenvalue = is_double ? T(1e-8) : T(1e-5);  // projection floor, relative to max(1, |H|)
  qp::OcpQpSettings<T> qp = sqp_qp_settings<T>();                            // settings of every QP solve
  RtiScheme rti_scheme = RtiScheme::AdvancedStep;      // RTI: where the QP is solved (see RtiScheme)
  int rti_qp_max_iterations = 20;                       // RTI: cap of one warm-started QP (the tick's own
                                                        // ... budget, mpc::WorkBudget, bounds all of them)
  // RTI: all four QP tolerances (<= 0: settings.qp's). One Gauss-Newton step per tick: accuracy beyond the
  // linearization's is not used. Reference landing (N = 100), IPM iterations per tick median / mean: 9 / 8.1 at
  // 1e-6 (the QPs that need more than rti_close_start_after keep the far start), 4 / 5.4 at 1e-5, 3 / 4.6 at
  // 3e-5, the same landing (8 061, 8 059, 8 059 N s, touchdown 24.89 s); 200 runs of each campaign at 3e-5 as
  // at 1e-5 but for stretch-random (200 against 199 landed) and stretch (193 against 194).
  T rti_qp_tolerance = T(3e-5);
  // RTI warm start of the IPM (replacing settings.qp's warm_start_floor / warm_start_mu): a start near the
  // boundary converges in few iterations when the active set carries over from the last tick, and stalls
  // when it changes. So: near (close_*) after an RTI QP that was solved within rti_close_start_after IPM
  // iterations (its warm start was good, so the plan's active set is settled), else far (far_*); < 0:
  // always far. Reference landing (N = 100): median 4 IPM iterations per tick, mean 7.5, one at the cap of
  // 20; always far 8, 8.4 and 1; the earlier single start (1e-2, 100 x) 8, 9.7 and 69 (docs/qp-solver.md).
  int rti_close_start_after = 6;                        // [IPM iterations] of the last RTI QP
  T rti_close_start_floor = T(1e-3);                    // near: slacks t, s >= this
  T rti_close_start_mu = T(0.03);                       // near: every lam t, nu s >= this * data scale
  T rti_far_start_floor = T(1e-2);                      // far: slacks t, s >= this
  T rti_far_start_mu = T(0.1);                          // far: every lam t, nu s >= this * data scale
  // RTI: proximal (Levenberg-Marquardt) weights on the inputs [1/N^2, 1/rad^2]: each RTI QP also costs
  // rho_i (u_k,i - ubar_k,i)^2, ubar the plan it is linearized at (0: off, the default; docs/design.md).
  std::array<T, 2> rti_input_prox = {T(0), T(0)};
  // RTI refinement (a multi-iteration RTI, advanced step only): after the preparation's QP, up to
  // rti_refine_iterations more Gauss-Newton iterations (linearize at the new plan, QP at the same x_pred),
  // each while the last QP moved some input of the plan's first rti_refine_horizon_fraction of nodes by more
  // than rti_refine_step of its range (the far plan changes every tick as the horizon extends into flight
  // not planned before, and hardly moves the command). A refinement is kept only when all the preparation's
  // QPs together converge within rti_refine_qp_iterations IPM iterations; else the plan, the duals and
  // the Riccati gains of the iteration before it are restored (the budget's iterations stay spent).
  // One iteration per tick lags the converged solution where the plan changes fast (the first seconds of
  // the reference descent): 1.05 m from Ipopt every tick, the converged full SQP 0.02 m (docs/verification.md).
  int rti_refine_iterations = 1;
  T rti_refine_step = T(0.02);                          // [fraction of the input's range]
  T rti_refine_horizon_fraction = T(0.5);               // [fraction of N] nodes whose inputs trigger it
  int rti_refine_qp_iterations = 12;                    // [IPM iterations] of all the preparation's QPs
  int cold_qp_max_iterations = 200;                     // cap of a cold-started QP (within the budget)
  // Advanced-step feedback: the first-order correction is trusted while every |x_i - x_predicted_i| is
  // within this [m, m, rad, m/s, m/s, rad/s]; beyond, feedback solves the QP at x (a fallback).
  std::array<T, 6> feedback_trust = {T(5), T(5), T(0.1), T(2), T(2), T(0.3)};
};

}  // namespace rocket::mpc
