#pragma once
// Options of the SQP (both modes) and of the QP it calls.

#include "firmware/qp/qp_settings.hpp"

namespace rocket::mpc {

enum class HessianMode : unsigned char {
  GaussNewton,  // cost Hessian only (constant; the RTI default)
  Exact,        // cost Hessian + sum_k Hessian of pi_k' F_k, projected stage-wise onto the PD cone
};

template <typename T>
struct SqpSettings {
  static constexpr bool is_double = sizeof(T) >= 8;

  int max_iterations = 50;                              // full mode: SQP iteration cap
  T kkt_tolerance = is_double ? T(1e-8) : T(1e-4);      // full mode: scaled NLP KKT residual
  T armijo = T(1e-4);                                   // sufficient-decrease fraction of the merit
  T backtrack = T(0.5);                                 // step reduction per line-search trial
  int max_backtracks = 20;                              // line-search trials per iteration
  T merit_penalty_margin = T(1.1);                      // nu = margin * max |pi| (L1 merit on defects)
  HessianMode rti_hessian = HessianMode::GaussNewton;   // Hessian of feedback()
  HessianMode full_hessian = HessianMode::Exact;        // Hessian of solve() once close (see exact_below_kkt)
  T exact_below_kkt = T(1e-3);                          // full mode: Gauss-Newton until the KKT residual is below
  T full_qp_tolerance = is_double ? T(1e-10) : T(1e-5); // full mode: all four QP tolerances
  T merit_noise = is_double ? T(1e-11) : T(1e-5);       // relative merit change treated as round-off
  T hessian_min_eigenvalue = is_double ? T(1e-8) : T(1e-5);  // projection floor, relative to max(1, |H|)
  qp::OcpQpSettings<T> qp{};                            // settings of every QP solve
  int rti_qp_max_iterations = 30;                       // RTI: QP iteration cap per tick
  int cold_qp_max_iterations = 200;                     // first solve / after reset: cold-start cap
};

}  // namespace rocket::mpc
