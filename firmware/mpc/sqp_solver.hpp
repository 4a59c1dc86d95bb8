#pragma once
// Multiple-shooting SQP with a Gauss-Newton Hessian over the OCP of one formulation.
//
// Real-time iteration, advanced-step scheme (RtiScheme::AdvancedStep, the default):
//   feedback(x) [measurement -> command: u_0 = u_0* + K_0 (x - x_pred), clamped; no QP]
//   -> shift(dt) [also applies the first-order correction to the rest of the plan]
//   -> prepare(x_pred) [linearize, then the warm-started QP at the predicted next state x_pred; where that
//      QP moved the plan's near inputs, a refinement: linearize and solve again, kept if its QP converges
//      within SqpSettings::rti_refine_qp_iterations (refine())].
//   feedback(x) solves the QP at x instead (a fallback) when x - x_pred is outside settings.feedback_trust
//   or nothing is prepared.
// Real-time iteration, standard scheme: prepare() linearizes only; feedback(x) solves the QP at x.
// Full mode:            solve(x0) iterates prepare + QP + merit line search until the NLP KKT
//                       residual is below settings.kkt_tolerance. Hessian (HessianMode::Exact):
//                       Gauss-Newton far from a solution; near it the unmodified exact Hessian
//                       (Newton), whose QP the IPM solves with its own per-iteration inertia
//                       correction; where the QP's solution is still not convex on the null space
//                       of the dynamics, a diagonal shift of the whole QP, stage-wise projection
//                       last; a Gauss-Newton step where that step fails the line search.
// Work: every QP takes its IPM iterations from the caller's WorkBudget (a cold retry only from what is
// left); solve() also stops when the budget's SQP iterations or deadline run out.
// Heap-free: every array is a fixed-size member; one object holds the whole solver state.

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "firmware/common/clock.hpp"
#include "firmware/common/fault_hook.hpp"
#include "firmware/common/noinline.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_kkt.hpp"
#include "firmware/mpc/ocp_model.hpp"
#include "firmware/mpc/ocp_qp_builder.hpp"
#include "firmware/mpc/safe_law.hpp"
#include "firmware/mpc/sqp_settings.hpp"
#include "firmware/mpc/sqp_status.hpp"
#include "firmware/mpc/work_budget.hpp"
#include "firmware/qp/ipm.hpp"

namespace rocket::mpc {

template <typename T>
struct SqpStats {
  int sqp_iterations = 0;    // SQP iterations of the last call (RTI: 1; 2 with a kept refinement)
  int qp_iterations = 0;     // IPM iterations summed over the last call
  T kkt = T(0);              // scaled NLP KKT residual (full mode: at return; RTI: before the step)
  T objective = T(0);        // NLP objective of the returned iterate
  T max_defect = T(0);       // [state units] largest |F(x_k, u_k) - x_{k+1}| before the last step
  T step = T(0);             // last line-search step length (1 for RTI)
  int hessian_corrections = 0;  // full mode: QPs redone with a shifted or projected exact Hessian, or Gauss-Newton
  int second_order_corrections = 0;  // full mode: corrections tried (line search, rejected full steps)
  int second_order_accepted = 0;     // ... and accepted
  bool feedback_qp = false;  // advanced-step RTI: this feedback solved a QP (a fallback from the first-order correction)
  int refinements = 0;            // RTI preparation: refinement iterations kept (SqpSettings::rti_refine_*)
  int refinements_discarded = 0;  // ... and not kept (their QP did not converge within the allowance)
  qp::QpStatus qp_status = qp::QpStatus::InvalidInput;  // status of the last QP
};

template <typename T, typename Dims>
class SqpSolver {
 public:
  static constexpr int N = Dims::horizon;
  static constexpr int NX = Dims::nx;
  static constexpr int NU = Dims::nu;
  static constexpr std::size_t Ns = static_cast<std::size_t>(N);
  using QpDims = typename Dims::Qp;
  using Model = OcpModel<T, Dims>;
  using State = typename Model::State;  // OCP state [s; v] (mpc/ocp_model.hpp; the vehicle's state when nr = 0)
  using Input = model::Input<T>;
  using QpData = qp::OcpQpData<T, QpDims>;
  using QpSolution = qp::OcpQpSolution<T, QpDims>;
  using StateTrajectory = std::array<State, Ns + 1>;  // nx x (N+1), node k at t0 + k h (OCP states)
  using InputTrajectory = std::array<Input, Ns>;      // nu x N, held over interval k

  // Sets the formulation; the next solve starts cold.
  ROCKET_NOINLINE void configure(const OcpConfig<T>& config, const SqpSettings<T>& settings) {
    config_ = config;
    settings_ = settings;
    params_ = model::model_parameters(config.vehicle);
    data_.reset();
    set_constant_terms<T, Dims>(config_, data_);
    exact_in_data_ = false;
    prox_in_data_ = false;
    has_duals_ = false;
    last_rti_qp_solved_ = false;
    prepared_ = false;
    correction_pending_ = false;
  }

  // Dynamically consistent guess: roll the model out under a simple guidance law from x0; zero duals.
  ROCKET_NOINLINE void cold_start(const State& x0) {
    SafeLawGains<T> g;
    g.lateral_gain = T(0.003);
    g.lateral_rate_gain = T(0.05);
    g.descent_gain = T(0.1);
    g.descent_min = T(1);
    x_[0] = x0;
    for (std::size_t k = 0; k < Ns; ++k) {
      u_[k] = safe_law(Model::vehicle(x_[k]), config_.vehicle, config_.pad_x(), g);
      x_[k + 1] = Model::template step<Dims::substeps>(x_[k], u_[k], params_, config_.interval);
    }
    qp_sol_.set_zero();
    has_duals_ = false;
    last_rti_qp_solved_ = false;
    prepared_ = false;
    correction_pending_ = false;
  }

  // Receding horizon: moves the primal-dual iterate forward by dt [s] (linear interpolation of the
  // states, piecewise-constant inputs, nearest-node duals); the tail repeats the last node.
  ROCKET_NOINLINE void shift(T dt) {
    apply_feedback_correction();
    const T h = config_.interval;
    for (std::size_t k = 0; k <= Ns; ++k) {
      const T tau = (static_cast<T>(k) * h + dt) / h;  // position in old intervals
      std::size_t j = static_cast<std::size_t>(tau);
      T f = tau - static_cast<T>(j);
      if (j >= Ns) {
        j = Ns;
        f = T(0);
      }
      const std::size_t near = (f < T(0.5) || j == Ns) ? j : j + 1;
      x_[k] = (f > T(0)) ? State(x_[j] + f * (x_[j + 1] - x_[j])) : x_[j];
      shift_node_duals(k, near);
      if (k < Ns) {
        const std::size_t ju = j < Ns ? j : Ns - 1;
        u_[k] = u_[ju];
        const std::size_t nu_near = near < Ns ? near : Ns - 1;
        qp_sol_.pi[k] = qp_sol_.pi[nu_near];
        qp_sol_.lam_lbu[k] = qp_sol_.lam_lbu[nu_near];
        qp_sol_.lam_ubu[k] = qp_sol_.lam_ubu[nu_near];
      }
    }
    prepared_ = false;
  }

  // Replaces the settings; the iterate, the duals and a preparation are kept.
  void set_settings(const SqpSettings<T>& settings) { settings_ = settings; }

  // Test-only (firmware/common/fault_hook.hpp; an empty type in flight images): faults injected into the QPs.
  void set_fault_hook(const FaultHook& hook) { fault_hook_ = hook; }

  // Offset-free MPC: the prediction model's mass [kg] and disturbance accelerations d [m/s^2, m/s^2, rad/s^2]
  // (the navigation filter's estimates) and the references they imply. Takes effect at the next
  // linearization (prepare(), or the next full-mode iteration); the iterate and the duals are kept.
  ROCKET_NOINLINE void set_model(T mass, const model::Disturbance<T>& d, const model::State<T>& state_reference,
                                 const Input& input_reference) {
    config_.vehicle.mass = mass;
    config_.state_reference = state_reference;
    config_.input_reference = input_reference;
    params_ = model::model_parameters(config_.vehicle, d);
    for (int k = 0; k <= N; ++k) set_stage_cost<T, Dims>(k, config_, data_);
    exact_in_data_ = false;
    prox_in_data_ = false;
    prepared_ = false;
  }

  // RTI preparation, before the measurement. Advanced step: linearizes at the current iterate and solves
  // the QP at x_predicted (the expected next measurement); its solution becomes the iterate, and its last
  // Riccati factorization is kept for feedback(). Standard: linearizes only. Returns the QP's status as
  // feedback() will report it (Solved or QpMaxIterations: prepared), or why nothing is prepared.
  [[nodiscard]] ROCKET_NOINLINE SqpStatus prepare(const State& x_predicted, WorkBudget& budget) {
    apply_feedback_correction();
    prepared_ = false;
    stats_ = SqpStats<T>{};
    if (!x_predicted.allFinite()) return SqpStatus::InvalidInput;
    if (!linearize(settings_.rti_hessian == HessianMode::Exact && has_duals_)) return SqpStatus::NonFinite;
    if (settings_.rti_scheme == RtiScheme::Standard) {
      prepared_ = true;
      prepared_status_ = SqpStatus::Solved;
      return SqpStatus::Solved;
    }
    stats_.sqp_iterations = 1;
    SqpStatus st = rti_qp(x_predicted, budget);
    if (!usable(st)) return st;
    if (st == SqpStatus::Solved) st = refine(x_predicted, budget);
    x_predicted_ = x_predicted;
    prepared_ = true;
    prepared_status_ = st;
    return st;
  }
  [[nodiscard]] SqpStatus prepare(const State& x_predicted) {
    WorkBudget unlimited;
    return prepare(x_predicted, unlimited);
  }

  // RTI feedback at the measured (or estimated) state x. Advanced step, x within settings.feedback_trust
  // of the prepared x_predicted: u_0 = u_0* + K_0 (x - x_predicted) clamped to the actuator box (the
  // tangential predictor of the prepared QP's last factorization, barrier terms included), O(nu nx) work;
  // the rest of the plan is corrected in shift(). Otherwise one warm-started QP at x around the prepared
  // linearization (stats().feedback_qp), within the budget. Standard scheme: always that QP.
  [[nodiscard]] ROCKET_NOINLINE SqpStatus feedback(const State& x, WorkBudget& budget) {
    if (!x.allFinite()) return SqpStatus::InvalidInput;
    if (!prepared_) return SqpStatus::NotPrepared;
    prepared_ = false;
    if (settings_.rti_scheme == RtiScheme::AdvancedStep && within_trust(x)) {
      const State dx = x - x_predicted_;
      Input u0 = u_[0] + qp_.feedback_gain0() * dx;
      if (!u0.allFinite()) return feedback_qp(x, budget);  // a degenerate factorization: no usable gain
      clamp_to_actuators(u0, config_.vehicle);
      u_[0] = u0;
      x_[0] = x;
      correction_dx0_ = dx;
      correction_pending_ = true;
      stats_.feedback_qp = false;
      return prepared_status_;
    }
    return feedback_qp(x, budget);
  }
  [[nodiscard]] SqpStatus feedback(const State& x) {
    WorkBudget unlimited;
    return feedback(x, unlimited);
  }

  // Advanced step: applies the first-order correction of the last feedback to the whole plan (one forward
  // pass of the prepared factorization's gains: dx_k, du_k for dx_0 = x - x_predicted; inputs clamped to
  // the box), unless the correction leaves kRolloutTrustFactor times the trust region at some node (then
  // only node 0 is corrected: a factorization with extreme barrier terms, e.g. of an IPM driven far past
  // its tolerance, has no usable gains beyond the first stage). shift() and prepare() call it; idempotent.
  ROCKET_NOINLINE void apply_feedback_correction() {
    if (!correction_pending_) return;
    correction_pending_ = false;
    qp_.x0_sensitivity(correction_dx0_, du_, dx_);
    for (std::size_t k = 1; k <= Ns; ++k) {
      if (!within_trust_step(dx_[k], kRolloutTrustFactor)) return;
    }
    for (std::size_t k = 1; k < Ns; ++k) {
      if (!du_[k].allFinite()) return;
    }
    for (std::size_t k = 1; k < Ns; ++k) {
      Input u = u_[k] + du_[k];
      clamp_to_actuators(u, config_.vehicle);
      u_[k] = u;
    }
    for (std::size_t k = 1; k <= Ns; ++k) x_[k] += dx_[k];
  }

  // Full mode within a tick's budget: at most budget.sqp_iterations SQP iterations (and max_iterations when
  // >= 0, and settings' max_iterations), QPs capped by budget.qp_iterations; BudgetExhausted when a cap below
  // settings' max_iterations, the budget or the deadline runs out.
  [[nodiscard]] ROCKET_NOINLINE SqpStatus solve(const State& x0, WorkBudget& budget, int max_iterations = -1) {
    int cap = budget.sqp_iterations < settings_.max_iterations ? budget.sqp_iterations : settings_.max_iterations;
    if (max_iterations >= 0 && max_iterations < cap) cap = max_iterations;
    return solve_within(x0, cap, cap < settings_.max_iterations, budget, false);
  }

  // Full mode: SQP to the KKT tolerance with an L1-merit backtracking line search, without a work budget
  // (pre-flight). max_iterations < 0 uses settings.max_iterations.
  [[nodiscard]] ROCKET_NOINLINE SqpStatus solve(const State& x0, int max_iterations = -1) {
    WorkBudget unlimited;
    return solve_within(x0, max_iterations >= 0 ? max_iterations : settings_.max_iterations, false, unlimited, true);
  }

 private:
  // The full mode's iterations; cap_sqp SQP iterations (budget_caps: the tick's budget set it, and reaching
  // it is BudgetExhausted rather than MaxIterations). second_order: the line search's second-order
  // corrections (pre-flight only: their rollouts are outside a tick's budget of IPM iterations).
  [[nodiscard]] ROCKET_NOINLINE SqpStatus solve_within(const State& x0, int cap_sqp, bool budget_caps, WorkBudget& budget,
                                                       bool second_order) {
    if (!x0.allFinite()) return SqpStatus::InvalidInput;
    apply_feedback_correction();
    prepared_ = false;
    stats_ = SqpStats<T>{};
    x_[0] = x0;
    last_shift_ = T(0);
    T qp_tol_factor = T(1);          // the QPs' tolerance relative to the inexact-SQP rule (below)
    T last_kkt = T(0);
    for (int it = 0;; ++it) {
      bool newton = false;  // this iteration's QP has the unmodified exact Hessian
      if (!linearize(false)) return SqpStatus::NonFinite;
      stats_.objective = nlp_objective(x_, u_);
      if (has_duals_) {
        if (it == 0) multipliers_ = qp_sol_;  // warm start: the previous solution's multipliers
        stats_.kkt = ocp_kkt_residual<T, Dims>(data_, x_, u_, defects_, multipliers_).max();
        if (stats_.kkt <= settings_.kkt_tolerance) return SqpStatus::Solved;
        // Far from a solution the Gauss-Newton model steps further (and to better local minima from a
        // cold start); close to it, or once Gauss-Newton stalls, the exact Hessian converges quadratically.
        if (settings_.full_hessian == HessianMode::Exact &&
            (stats_.kkt <= settings_.exact_below_kkt || it >= settings_.exact_after_iterations)) {
          newton = true;
          add_exact_hessian(false);
        }
      } else if (it == 0) {
        multipliers_.set_zero();
      }
      T model_at_iterate = ocp_objective<T, Dims>(data_, x_, u_);
      if (it >= cap_sqp) return budget_caps ? SqpStatus::BudgetExhausted : SqpStatus::MaxIterations;
      if (budget.exhausted()) return SqpStatus::BudgetExhausted;
      --budget.sqp_iterations;
      stats_.sqp_iterations = it + 1;

      const int cap = has_duals_ ? settings_.qp.max_iterations : settings_.cold_qp_max_iterations;
      // Inexact SQP: the QP needs only a fraction of the current KKT residual in accuracy. The QP measures it in
      // its own scaling (relative to its largest data, e.g. soft_l1), which can hide a term the SQP's test sees
      // (a soft side's slack with its multiplier off its penalty: nu s = 2.5e-5, 1e-11 to the QP, 2e-7 to the
      // SQP's test); then every QP returns the same point. So where the residual stalls (not halved since the
      // last iteration), the following QPs are solved 100 times tighter each time, the factor down to
      // stalled_qp_tolerance / full_qp_tolerance.
      if (has_duals_ && it > 0 && stats_.kkt > settings_.kkt_stall_ratio * last_kkt) {
        qp_tol_factor = std::fmax(qp_tol_factor * T(0.01), settings_.stalled_qp_tolerance / settings_.full_qp_tolerance);
      }
      last_kkt = stats_.kkt;
      const T qp_tol = has_duals_ ? std::fmin(settings_.qp.tol_stationarity,
                                              std::fmax(settings_.full_qp_tolerance, T(0.01) * stats_.kkt)) *
                                        qp_tol_factor
                                  : settings_.qp.tol_stationarity;
      qp::QpStatus qs = solve_qp(x0, cap, qp_tol, budget, !newton, newton ? settings_.newton_qp_inertia_shift : T(0));
      if (newton && !(qs == qp::QpStatus::Solved && convex_solution(qs))) {
        // The unmodified Hessian is not positive definite on the null space of the dynamics here:
        // shift its diagonal by delta, 10 delta, ... (inertia correction), then project stage-wise.
        // The first shift is a third of the last one that worked (Ipopt's rule), at least inertia_shift.
        T shift = std::fmax(settings_.inertia_shift, last_shift_ / T(3));
        last_shift_ = T(0);
        for (int attempt = 0; attempt <= settings_.inertia_shift_attempts; ++attempt) {
          const bool project = attempt == settings_.inertia_shift_attempts;
          ++stats_.hessian_corrections;
          if (budget.qp_iterations <= 0) return SqpStatus::BudgetExhausted;
          add_exact_hessian(project, project ? T(0) : shift);
          qp_sol_ = multipliers_;  // warm start from the multiplier iterate, not the failed QP
          has_duals_ = true;
          qs = solve_qp(x0, cap, qp_tol, budget, project);
          if (convex_solution(qs)) {
            if (!project) last_shift_ = shift;
            break;
          }
          shift *= settings_.inertia_shift_growth;
        }
        model_at_iterate = ocp_objective<T, Dims>(data_, x_, u_);
      }
      if (!qp_usable(qs)) return SqpStatus::QpFailed;

      T alpha = T(1);
      bool accepted = line_search(it == 0, model_at_iterate, alpha, second_order);
      if (!accepted && exact_in_data_) {
        // The exact-Hessian step (shifted or projected far from the unmodified Hessian) is not a
        // descent direction of the merit here: redo this iteration with the Gauss-Newton Hessian.
        if (budget.qp_iterations <= 0) return SqpStatus::BudgetExhausted;
        ++stats_.hessian_corrections;
        restore_gauss_newton_costs();
        model_at_iterate = ocp_objective<T, Dims>(data_, x_, u_);
        qp_sol_ = multipliers_;
        has_duals_ = true;
        qs = solve_qp(x0, cap, qp_tol, budget);
        if (!qp_usable(qs)) return SqpStatus::QpFailed;
        accepted = line_search(false, model_at_iterate, alpha, second_order);
      }
      if (!accepted) return SqpStatus::LineSearchFailed;
      x_ = xt_;
      u_ = ut_;
      blend_multipliers(alpha);
      stats_.step = alpha;
#ifdef SQP_TRACE
      SQP_TRACE(it, stats_.kkt, stats_.objective, alpha, qp_sol_.iterations, stats_.max_defect);
#endif
    }
  }


 public:
  const StateTrajectory& states() const { return x_; }
  const InputTrajectory& inputs() const { return u_; }
  const QpSolution& qp_solution() const { return qp_sol_; }
  const QpData& qp_data() const { return data_; }
  const SqpStats<T>& stats() const { return stats_; }
  const OcpConfig<T>& config() const { return config_; }
  const SqpSettings<T>& settings() const { return settings_; }
  bool has_duals() const { return has_duals_; }
  bool prepared() const { return prepared_; }
  const State& predicted_state() const { return x_predicted_; }  // advanced step: x0 of the prepared QP

  // Replaces the multipliers (e.g. with those of a reference solution); the next QP is warm-started
  // from them. The primal part of m is not used: every QP starts from the iterate (x, u).
  ROCKET_NOINLINE void set_multipliers(const QpSolution& m) {
    apply_feedback_correction();
    qp_sol_ = m;
    has_duals_ = true;
    prepared_ = false;
  }

  // NLP KKT residual at the current primal iterate with multipliers m (relinearizes; the measure of
  // the full mode's termination test, mpc/ocp_kkt.hpp).
  ROCKET_NOINLINE KktResidual<T> kkt_residual_at(const QpSolution& m) {
    apply_feedback_correction();
    prepared_ = false;
    if (!linearize(false)) {
      const T inf = std::numeric_limits<T>::infinity();
      return KktResidual<T>{inf, inf, inf, inf};
    }
    return ocp_kkt_residual<T, Dims>(data_, x_, u_, defects_, m);
  }

  // Replaces the primal iterate (e.g. with a plan from elsewhere); duals are kept.
  ROCKET_NOINLINE void set_iterate(const StateTrajectory& x, const InputTrajectory& u) {
    x_ = x;
    u_ = u;
    prepared_ = false;
    correction_pending_ = false;
  }

 private:
  static bool qp_usable(qp::QpStatus s) {
    return s == qp::QpStatus::Solved || s == qp::QpStatus::MaxIterations || s == qp::QpStatus::BudgetExhausted;
  }

  // One RTI QP at x0 around the current linearization, warm-started when there are duals, within the
  // budget; a full step.
  // refinement_cap >= 0: the QP of a refinement (refine()), capped at it, from the near warm start whatever
  // the last QP took (the last QP's active set is the best guess of this one's), without a cold retry (a
  // refinement that fails is discarded).
  SqpStatus rti_qp(const State& x0, WorkBudget& budget, int refinement_cap = -1) {
    const bool refinement = refinement_cap >= 0;
    int cap = has_duals_ ? settings_.rti_qp_max_iterations : settings_.cold_qp_max_iterations;
    if (refinement && refinement_cap < cap) cap = refinement_cap;
    const bool close =
        refinement || (last_rti_qp_solved_ && last_rti_qp_iterations_ <= settings_.rti_close_start_after);
    qp::OcpQpSettings<T> warm = settings_.qp;
    warm.warm_start_floor = close ? settings_.rti_close_start_floor : settings_.rti_far_start_floor;
    warm.warm_start_mu = close ? settings_.rti_close_start_mu : settings_.rti_far_start_mu;
    const int before = stats_.qp_iterations;
    add_rti_prox();
    const qp::QpStatus qs = solve_qp(x0, cap, settings_.rti_qp_tolerance, budget, !refinement, T(0), &warm);
    last_rti_qp_solved_ = qs == qp::QpStatus::Solved && stats_.qp_iterations - before == qp_sol_.iterations;
    last_rti_qp_iterations_ = qp_sol_.iterations;
    stats_.step = T(1);
    if (!qp_usable(qs)) return SqpStatus::QpFailed;
    if constexpr (Dims::rti_refinement) last_rti_input_step_ = plan_input_step();  // refine()'s trigger
    for (std::size_t k = 0; k <= Ns; ++k) x_[k] = qp_sol_.x[k];
    for (std::size_t k = 0; k < Ns; ++k) u_[k] = qp_sol_.u[k];
    stats_.objective = nlp_objective(x_, u_);
    if (qs == qp::QpStatus::Solved) return SqpStatus::Solved;
    return qs == qp::QpStatus::BudgetExhausted ? SqpStatus::BudgetExhausted : SqpStatus::QpMaxIterations;
  }

  // [fraction of the range] largest |u_qp - u| of the QP's solution against the iterate over the plan's
  // first rti_refine_horizon_fraction of nodes (at least one).
  T plan_input_step() const {
    const T range[2] = {config_.vehicle.thrust_max - config_.vehicle.thrust_min, T(2) * config_.vehicle.nozzle_max};
    const T nodes = std::ceil(settings_.rti_refine_horizon_fraction * static_cast<T>(N));
    const std::size_t n = nodes < T(1) ? 1 : (nodes > static_cast<T>(N) ? Ns : static_cast<std::size_t>(nodes));
    T step = T(0);
    for (std::size_t k = 0; k < n; ++k) {
      for (int i = 0; i < NU; ++i) {
        step = std::fmax(step, std::fabs(qp_sol_.u[k][i] - u_[k][i]) / range[i]);
      }
    }
    return step;
  }

  // The RTI refinement (SqpSettings::rti_refine_*) after a solved preparation QP at x_predicted: further
  // Gauss-Newton iterations while the last one moved the plan's near inputs by more than rti_refine_step,
  // each kept only when its linearization is finite and its QP converges within what is left of
  // rti_refine_qp_iterations and of the budget; else the plan, the duals and the gains of the iteration
  // before it are restored (the command and the plan's correction are then those of the preparation without
  // it, bit for bit; the QP data stay the linearization at that plan, which the fallback QP solves around;
  // the budget's iterations stay spent). Returns Solved, the prepared QP's status either way. Without the
  // storage (OcpDims' RTI_REFINEMENT) it does nothing; a member template, so that an explicit instantiation
  // of such a solver does not compile its body.
  template <bool kWithStorage = Dims::rti_refinement>
  SqpStatus refine(const State& x_predicted, WorkBudget& budget) {
    if constexpr (!kWithStorage) {
      static_cast<void>(x_predicted);
      static_cast<void>(budget);
      return SqpStatus::Solved;
    } else {
      for (int r = 0; r < settings_.rti_refine_iterations; ++r) {
        if (!(last_rti_input_step_ > settings_.rti_refine_step)) break;
        const int allowance = settings_.rti_refine_qp_iterations - stats_.qp_iterations;
        if (allowance < kMinRefineQpIterations || budget.qp_cap(allowance) < kMinRefineQpIterations ||
            budget.deadline.expired())
          break;
        RefineBackup& b = refine_backup_;
        b.x = x_;
        b.u = u_;
        b.sol = qp_sol_;
        qp_.save_gains(b.gains);
        b.input_step = last_rti_input_step_;
        b.last_solved = last_rti_qp_solved_;
        b.last_iterations = last_rti_qp_iterations_;
        b.max_defect = stats_.max_defect;
        b.objective = stats_.objective;
        const bool kept = linearize(settings_.rti_hessian == HessianMode::Exact && has_duals_) &&
                          rti_qp(x_predicted, budget, allowance) == SqpStatus::Solved;
        if (!kept) {
          x_ = b.x;
          u_ = b.u;
          qp_sol_ = b.sol;
          qp_.restore_gains(b.gains);
          has_duals_ = true;
          last_rti_qp_solved_ = b.last_solved;
          last_rti_qp_iterations_ = b.last_iterations;
          last_rti_input_step_ = b.input_step;
          stats_.max_defect = b.max_defect;
          stats_.objective = b.objective;
          stats_.qp_status = qp::QpStatus::Solved;
          ++stats_.refinements_discarded;
          break;
        }
        ++stats_.sqp_iterations;
        ++stats_.refinements;
      }
      return SqpStatus::Solved;
    }
  }
  // [IPM iterations] a refinement QP needs at the least (a warm-started RTI QP converges in 3 at best).
  static constexpr int kMinRefineQpIterations = 3;

  // settings.rti_input_prox's rho_i (u_k,i - ubar_k,i)^2 in the QP's stage costs, ubar = the inputs of the
  // linearization (u_ when it is added). It stays until the next linearization, so that a feedback QP at
  // the measurement (the fallback) solves the prepared QP's problem at another x0.
  void add_rti_prox() {
    if (prox_in_data_ || !rti_prox_enabled()) return;
    prox_center_ = u_;
    apply_rti_prox(T(1));
    prox_in_data_ = true;
  }
  void remove_rti_prox() {
    if (!prox_in_data_) return;
    apply_rti_prox(T(-1));
    prox_in_data_ = false;
  }
  bool rti_prox_enabled() const {
    for (const T rho : settings_.rti_input_prox)
      if (rho != T(0)) return true;
    return false;
  }
  void apply_rti_prox(T sign) {
    for (int i = 0; i < NU; ++i) {
      const T rho2 = sign * T(2) * settings_.rti_input_prox[static_cast<std::size_t>(i)];
      if (rho2 == T(0)) continue;
      for (std::size_t k = 0; k < Ns; ++k) {
        data_.R[k](i, i) += rho2;
        data_.r[k][i] -= rho2 * prox_center_[k][i];
      }
    }
  }

  bool within_trust(const State& x) const { return within_trust_step(State(x - x_predicted_)); }

  // Every |dx_i| of the vehicle's state within scale times settings.feedback_trust (false for a NaN). The
  // previous-input states are the command in flight: the same in the prediction and at the feedback.
  bool within_trust_step(const State& dx, T scale = T(1)) const {
    for (int i = 0; i < Model::NS; ++i) {
      if (!(std::fabs(dx[i]) <= scale * settings_.feedback_trust[static_cast<std::size_t>(i)])) return false;
    }
    return true;
  }
  static constexpr T kRolloutTrustFactor = T(10);

  // The feedback's fallback: one warm-started QP at x around the prepared linearization, within the budget.
  SqpStatus feedback_qp(const State& x, WorkBudget& budget) {
    stats_ = SqpStats<T>{};
    stats_.sqp_iterations = 1;
    stats_.feedback_qp = settings_.rti_scheme == RtiScheme::AdvancedStep;
    return rti_qp(x, budget);
  }

  // The QP returned a point and its last factorization needed no pivot replacement (the QP model is
  // strictly convex there, so the step is a descent direction of the merit).
  bool convex_solution(qp::QpStatus s) const { return qp_usable(s) && qp_.last_pivot_fallbacks() == 0; }

  // NLP objective (the cost of the formulation, whatever Hessian the QP data holds).
  template <typename XArray, typename UArray>
  T nlp_objective(const XArray& x, const UArray& u) const {
    return mpc::nlp_objective<T, Dims>(config_, data_, x, u);
  }

  // A, B, b of every interval, the defects F(x_k, u_k) - x_{k+1} and the descent-rate row's pieces at the
  // current iterate; with exact = true also the exact-Hessian stage costs from the current multipliers.
  bool linearize(bool exact) {
    remove_rti_prox();
    restore_gauss_newton_costs();
    T max_defect = T(0);
    for (std::size_t k = 0; k < Ns; ++k) {
      State s_next;
      set_stage_dynamics<T, Dims>(static_cast<int>(k), x_[k], u_[k], params_, config_.interval, data_, s_next);
      defects_[k] = s_next - x_[k + 1];
      max_defect = std::fmax(max_defect, defects_[k].cwiseAbs().maxCoeff());
    }
    stats_.max_defect = max_defect;
    if constexpr (Dims::ng >= 3) {
      if (config_.braking_enabled() || config_.braking_upper_enabled()) {  // each node's descent piece at its height
        for (int k = 1; k <= N; ++k) {
          set_descent_row<T, Dims>(k, config_, x_[static_cast<std::size_t>(k)][gen::kY], data_);
        }
      }
    }
    if (exact) add_exact_hessian();
    return std::isfinite(max_defect);
  }

  // Puts the formulation's own (Gauss-Newton) stage costs back where data_ holds exact-Hessian ones.
  void restore_gauss_newton_costs() {
    if (!exact_in_data_) return;
    for (int k = 0; k <= N; ++k) set_stage_cost<T, Dims>(k, config_, data_);
    exact_in_data_ = false;
    prox_in_data_ = false;
  }

  // Multiplier iterate after a step of length alpha towards the QP's multipliers.
  void blend_multipliers(T alpha) {
    QpSolution& m = multipliers_;
    const QpSolution& q = qp_sol_;
    for (std::size_t k = 0; k <= Ns; ++k) {
      if (k < Ns) {
        m.pi[k] += alpha * (q.pi[k] - m.pi[k]);
        m.lam_lbu[k] += alpha * (q.lam_lbu[k] - m.lam_lbu[k]);
        m.lam_ubu[k] += alpha * (q.lam_ubu[k] - m.lam_ubu[k]);
      }
      m.lam_lbx[k] += alpha * (q.lam_lbx[k] - m.lam_lbx[k]);
      m.lam_ubx[k] += alpha * (q.lam_ubx[k] - m.lam_ubx[k]);
      m.lam_lg[k] += alpha * (q.lam_lg[k] - m.lam_lg[k]);
      m.lam_ug[k] += alpha * (q.lam_ug[k] - m.lam_ug[k]);
    }
  }

  // Replaces the stage costs of data_ by the exact Lagrangian Hessian at the iterate: with project =
  // true projected stage-wise onto the positive definite cone (eigenvalues >= the settings' floor).
  void add_exact_hessian(bool project = true, T shift = T(0)) {
    for (std::size_t k = 0; k < Ns; ++k) {
      typename Model::StateInputHessian H;
      Model::template lagrangian_hessian<Dims::substeps>(x_[k], u_[k], params_, config_.interval, multipliers_.pi[k], H);
      set_stage_exact_hessian<T, Dims>(static_cast<int>(k), config_, x_[k], u_[k], H, settings_.hessian_min_eigenvalue,
                                       data_, project, shift);
    }
    exact_in_data_ = true;
    prox_in_data_ = false;
  }

  // tolerance <= 0 keeps the QP settings' own tolerances. The QP's cap is max_iterations or what the budget
  // has left (0 left: the IPM returns its start point, the iterate itself, as MaxIterations); its
  // iterations are taken from the budget. cold_retry: a failed warm-started QP is solved once more from a
  // cold start, from what the budget has left. inertia_shift: the IPM's own inertia correction
  // (qp::OcpQpSettings::inertia_shift).
  // base: the QP settings to start from (default settings.qp).
  qp::QpStatus solve_qp(const State& x0, int max_iterations, T tolerance, WorkBudget& budget, bool cold_retry = true,
                        T inertia_shift = T(0), const qp::OcpQpSettings<T>* base = nullptr) {
    data_.x0 = x0;
    load_qp_start(x0);
    qp::OcpQpSettings<T> qs = base != nullptr ? *base : settings_.qp;
    qs.max_iterations = budget.qp_cap(max_iterations);
    if (qs.max_iterations < 0) qs.max_iterations = 0;
    qs.warm_start = has_duals_;
    qs.inertia_shift = inertia_shift;
    if (tolerance > T(0)) {
      qs.tol_stationarity = qs.tol_equality = qs.tol_inequality = qs.tol_complementarity = tolerance;
    }
    qp::QpStatus status = run_qp(qs, budget);
    if (cold_retry && !qp_usable(status) && qs.warm_start && status != qp::QpStatus::InvalidInput &&
        budget.qp_iterations > 0 && !budget.deadline.expired()) {
      // A stale dual warm start can stall the IPM: retry once from a cold start.
      load_qp_start(x0);
      qs.warm_start = false;
      qs.max_iterations = budget.qp_cap(settings_.cold_qp_max_iterations);
      status = run_qp(qs, budget);
    }
    stats_.qp_status = status;
    has_duals_ = qp_usable(status);
    return status;
  }

  // The QP's primal start: the iterate, with x0 at node 0.
  void load_qp_start(const State& x0) {
    for (std::size_t k = 0; k <= Ns; ++k) qp_sol_.x[k] = x_[k];
    qp_sol_.x[0] = x0;
    for (std::size_t k = 0; k < Ns; ++k) qp_sol_.u[k] = u_[k];
  }

  // One IPM solve, with the injected fault if there is one (never in a flight image: there the fault is the
  // constant None and these branches compile away). A NaN in the dynamics offset b lasts until the next
  // linearization rewrites it.
  qp::QpStatus run_qp(qp::OcpQpSettings<T> qs, WorkBudget& budget) {
    const QpFault fault = fault_hook_.qp();
    if (fault == QpFault::IterationCap) {
      qs.tol_stationarity = qs.tol_equality = qs.tol_inequality = qs.tol_complementarity = T(0);
      qs.min_step = T(0);  // past convergence the steps shrink: no MinStep exit before the cap
    } else if (fault == QpFault::NonFiniteData) {
      data_.b[Ns / 2][0] = std::numeric_limits<T>::quiet_NaN();
    }
    qp::QpStatus status = qp_.solve(data_, qs, qp_sol_, budget.deadline);
    budget.qp_iterations -= qp_sol_.iterations;
    stats_.qp_iterations += qp_sol_.iterations;
    if (fault == QpFault::Failure && qp_usable(status)) status = qp::QpStatus::MinStep;
    return status;
  }

  void shift_node_duals(std::size_t k, std::size_t from) {
    qp_sol_.lam_lbx[k] = qp_sol_.lam_lbx[from];
    qp_sol_.lam_ubx[k] = qp_sol_.lam_ubx[from];
    qp_sol_.lam_lg[k] = qp_sol_.lam_lg[from];
    qp_sol_.lam_ug[k] = qp_sol_.lam_ug[from];
    qp_sol_.sl_bx[k] = qp_sol_.sl_bx[from];
    qp_sol_.su_bx[k] = qp_sol_.su_bx[from];
    qp_sol_.sl_g[k] = qp_sol_.sl_g[from];
    qp_sol_.su_g[k] = qp_sol_.su_g[from];
  }

  // Backtracking line search on the weighted L1 merit phi = J + sum_k w_k' |defect_k| along the QP
  // step: one weight per defect component, kept above its multiplier (Powell's update: weights may
  // come down, never below margin * |pi|). On success the trial point xt_, ut_ is accepted with
  // step length alpha. Where the full step is rejected and raises the defects
  // (the Maratos effect: the dynamics' curvature, not the direction, spoils it), second-order corrections are
  // tried first (Nocedal & Wright 18.3; Ipopt's, on the QP's last factorization): the full step moved by the
  // QP solution's first-order response to shifting each offset b_k by the nonlinear remainder
  // F(z_k) - (A x_k + B u_k + b_k) at the last corrected point, accepted as a full step on the same Armijo
  // test (second_order: allowed); otherwise the search backtracks along the QP step.
  bool line_search(bool first, T model_at_iterate, T& alpha, bool second_order) {
    update_merit_weights(first);
    const T defect_l1 = weighted_defects_l1(defects_);
    const T phi0 = stats_.objective + defect_l1;
    const T predicted = model_at_iterate - qp_sol_.objective + defect_l1;  // QP model decrease
    const T noise = settings_.merit_noise * std::fmax(T(1), std::fabs(phi0));
    // Armijo on the merit; within round-off of phi0 only where the model itself predicts no more than
    // round-off (near a solution): elsewhere a step that far short of the decrease is no step.
    const T slack = predicted <= noise ? noise : T(0);
    const auto acceptable = [&](T phi, T a) {
      return std::isfinite(phi) && phi <= phi0 - settings_.armijo * a * std::fmax(predicted, T(0)) + slack;
    };
    alpha = T(1);
    for (int bt = 0; bt <= settings_.max_backtracks; ++bt) {
      trial(alpha);
      const T trial_defects = trial_defects_l1();
      const T phi = nlp_objective(xt_, ut_) + trial_defects;
      if (acceptable(phi, alpha)) return true;
      if (bt == 0 && second_order && trial_defects > defect_l1 && second_order_correction(acceptable, trial_defects))
        return true;
      alpha *= settings_.backtrack;
    }
    return false;
  }

  // The corrections of line_search(): true (trial point and the primal part of qp_sol_ = the corrected
  // full step) when one is accepted, else false with qp_sol_ as it was. xt_, ut_ hold the full step on
  // entry and trial_next_ its rollout. A further correction follows only where the last one cut the
  // defects by at least the factor second_order_defect_cut (Ipopt's kappa_soc); inputs are kept within
  // their bounds.
  template <typename Acceptable>
  bool second_order_correction(Acceptable&& acceptable, T full_step_defects) {
    T last_defects = full_step_defects;
    for (int c = 0; c < settings_.max_second_order_corrections; ++c) {
      // the rollout of the last trial point becomes its remainders, in place
      for (std::size_t k = 0; k < Ns; ++k) trial_next_[k] -= data_.A[k] * xt_[k] + data_.B[k] * ut_[k] + data_.b[k];
      if (!qp_.offset_sensitivity(trial_next_, du_, dx_)) return false;
      ++stats_.second_order_corrections;
      for (std::size_t k = 0; k <= Ns; ++k) {
        xt_[k] = qp_sol_.x[k] + dx_[k];
        if (k < Ns) ut_[k] = (qp_sol_.u[k] + du_[k]).cwiseMax(data_.lbu[k]).cwiseMin(data_.ubu[k]);
      }
      const T defects = trial_defects_l1();
      if (acceptable(nlp_objective(xt_, ut_) + defects, T(1))) {
        ++stats_.second_order_accepted;
        qp_sol_.x = xt_;
        qp_sol_.u = ut_;
        return true;
      }
      if (!(defects <= settings_.second_order_defect_cut * last_defects)) return false;
      last_defects = defects;
    }
    return false;
  }

  void update_merit_weights(bool first) {
    const T m = settings_.merit_penalty_margin;
    for (std::size_t k = 0; k < Ns; ++k) {
      const State lower = m * qp_sol_.pi[k].cwiseAbs();
      merit_weights_[k] = first ? lower : State(lower.cwiseMax(T(0.5) * (merit_weights_[k] + lower)));
    }
  }

  T weighted_defects_l1(const std::array<State, Ns>& d) const {
    T s = T(0);
    for (std::size_t k = 0; k < Ns; ++k) s += merit_weights_[k].dot(d[k].cwiseAbs());
    return s;
  }

  // Trial point z + alpha (z_qp - z) into xt_, ut_.
  void trial(T alpha) {
    for (std::size_t k = 0; k <= Ns; ++k) xt_[k] = x_[k] + alpha * (qp_sol_.x[k] - x_[k]);
    for (std::size_t k = 0; k < Ns; ++k) ut_[k] = u_[k] + alpha * (qp_sol_.u[k] - u_[k]);
  }

  // Weighted L1 defects of the trial point; keeps its rollout F(xt_k, ut_k) in trial_next_.
  T trial_defects_l1() {
    T s = T(0);
    for (std::size_t k = 0; k < Ns; ++k) {
      trial_next_[k] = Model::template step<Dims::substeps>(xt_[k], ut_[k], params_, config_.interval);
      s += merit_weights_[k].dot((trial_next_[k] - xt_[k + 1]).cwiseAbs());
    }
    return s;
  }

  OcpConfig<T> config_{};
  SqpSettings<T> settings_{};
  model::ModelParams<T> params_ = model::ModelParams<T>::Zero();
  StateTrajectory x_{};       // current primal iterate, states
  InputTrajectory u_{};       // current primal iterate, inputs
  StateTrajectory xt_{};      // line-search trial point
  InputTrajectory ut_{};
  std::array<State, Ns> defects_{};  // F(x_k, u_k) - x_{k+1} at the current iterate
  std::array<State, Ns> merit_weights_{};  // full mode: L1 merit weight of each defect component
  QpData data_{};
  bool exact_in_data_ = false;  // data_ holds exact-Hessian stage costs
  bool prox_in_data_ = false;   // data_ holds the RTI's proximal terms around prox_center_
  InputTrajectory prox_center_{};  // [N, rad] the inputs of the linearization the prox is centred at
  QpSolution qp_sol_{};       // last QP solution (the warm start of the next QP)
  QpSolution multipliers_{};  // full mode: multiplier iterate (damped like the primal step)
  std::array<State, Ns> trial_next_{};  // full mode: F(xt_k, ut_k) of the last trial point (trial_defects_l1)
  qp::OcpQpIpm<T, QpDims> qp_{};
  SqpStats<T> stats_{};
  T last_shift_ = T(0);       // full mode: the last diagonal shift that made the exact-Hessian QP convex
  bool has_duals_ = false;    // qp_sol_ holds multipliers usable as a warm start
  bool last_rti_qp_solved_ = false;  // the last RTI QP converged from its warm start (no cold retry)
  int last_rti_qp_iterations_ = 0;   // its IPM iterations (settings.rti_close_start_after)
  T last_rti_input_step_ = T(0);     // plan_input_step() of the last RTI QP
  struct RefineBackup {              // refine(): the iterate before a refinement, restored when it is not kept
    StateTrajectory x{};
    InputTrajectory u{};
    QpSolution sol{};
    typename qp::OcpQpIpm<T, QpDims>::Gains gains{};
    T input_step = T(0);
    T max_defect = T(0);
    T objective = T(0);
    bool last_solved = false;
    int last_iterations = 0;
  };
  struct NoRefineBackup {};
  std::conditional_t<Dims::rti_refinement, RefineBackup, NoRefineBackup> refine_backup_{};
  bool prepared_ = false;     // prepare() ran since the last iterate change
  SqpStatus prepared_status_ = SqpStatus::NotPrepared;  // what the prepared QP returned
  State x_predicted_ = State::Zero();  // [state units] advanced step: x0 of the prepared QP
  bool correction_pending_ = false;    // feedback() corrected u_0 only; the rest waits for shift()/prepare()
  State correction_dx0_ = State::Zero();  // x - x_predicted of that feedback
  std::array<Input, Ns> du_{};         // scratch of apply_feedback_correction()
  std::array<State, Ns + 1> dx_{};
  FaultHook fault_hook_{};    // test-only fault injection (empty in flight images)
};

}  // namespace rocket::mpc
