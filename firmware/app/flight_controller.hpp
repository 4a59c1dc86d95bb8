#pragma once
// The fixed-tick flight controller: measurement in, bounded command + status + telemetry out.
// Owns the tick logic (feedback/preparation split, work budget, fallbacks, re-initialization) around the
// pure-math SQP. One statically sized object, no heap; time only through the injected clock.
//
// A tick is feedback(measurement) -> the command goes out -> prepare(); step() does both. Every solve of
// a tick takes its work from one budget (settings.tick_qp_iterations, tick_sqp_iterations, budget_ns):
// the contract of docs/tick-contract.md.

#include <cstdint>

#include "firmware/app/controller_settings.hpp"
#include "firmware/app/controller_status.hpp"
#include "firmware/app/measurement_check.hpp"
#include "firmware/common/clock.hpp"
#include "firmware/common/fault_hook.hpp"
#include "firmware/common/noinline.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/mpc/safe_law.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "firmware/mpc/steady_state.hpp"
#include "firmware/nav/navigation_filter.hpp"

namespace rocket::app {

template <typename T>
struct Command {
  T thrust = T(0);  // [N] in [thrust_min, thrust_max]
  T nozzle = T(0);  // [rad] in [-nozzle_max, nozzle_max]
};

template <typename T>
struct Telemetry {
  mpc::SqpStatus sqp_status = mpc::SqpStatus::NotPrepared;  // this tick's solve (if any)
  qp::QpStatus qp_status = qp::QpStatus::InvalidInput;
  MeasurementStatus measurement = MeasurementStatus::Valid;
  int sqp_iterations = 0;
  int qp_iterations = 0;
  T kkt = T(0);                     // scaled KKT residual reported by the SQP
  T cost = T(0);                    // NLP objective of the plan
  model::State<T> predicted_next{}; // model prediction of the state one tick ahead under the command (prepare())
  std::uint64_t feedback_ns = 0;    // [ns] measurement -> command
  std::uint64_t prepare_ns = 0;     // [ns] preparation for the next tick, after the command (step() only)
  std::uint64_t total_ns = 0;       // [ns] feedback + preparation (step() only; else feedback_ns)
  bool overrun = false;             // the tick took longer than its period (step(); feedback() alone: so far)
  bool feedback_qp = false;         // advanced step: the command needed a QP at the measurement (a fallback)
  bool reinitializing = false;      // the safe law flies while the plan is re-initialized
  int feedback_qp_iterations = 0;   // IPM iterations of the feedback (0 on the advanced-step correction)
  int tick_qp_iterations = 0;       // IPM iterations of the whole tick, feedback and preparation (step() only)
  int tick_sqp_iterations = 0;      // SQP iterations of the whole tick (step() only)
  int consecutive_failures = 0;     // ticks in a row without a usable solve
  int consecutive_rejected = 0;     // ticks in a row without an accepted measurement
  // Navigation filter (settings.estimator.enabled; zero otherwise).
  nav::NavEstimate<T> estimate{};   // after this tick's command: the state expected at the next tick, d, mass (prepare())
  T nis = T(0);                     // normalized innovation squared of this tick's measurement (0: none used)
  int nis_rows = 0;                 // its degrees of freedom (0: no measurement corrected the filter this tick)
  bool mass_excited = false;        // the thrust varied enough for the mass to be estimated (prepare())
};

// What the preparation phase of a tick did. It starts with the prediction of the next tick's state under the
// command just sent (the filter's, or the model's), off the measurement-to-command path.
template <typename T>
struct PrepareReport {
  mpc::SqpStatus sqp_status = mpc::SqpStatus::NotPrepared;  // prepared QP, or the re-initialization's solve
  int qp_iterations = 0;            // IPM iterations of the preparation
  int refinements = 0;              // RTI refinement iterations kept (mpc::SqpSettings::rti_refine_*)
  int refinements_discarded = 0;    // ... and not kept
  std::uint64_t prepare_ns = 0;     // [ns]
  bool reinitializing = false;      // still re-initializing after this preparation
  bool overrun = false;             // feedback + preparation took longer than the tick period
  bool predicted = false;           // this preparation made the prediction below (it followed a feedback)
  model::State<T> predicted_next{}; // the state expected at the next tick under the command sent
  nav::NavEstimate<T> estimate{};   // the filter's estimate for the next tick (settings.estimator.enabled)
  bool mass_excited = false;        // the thrust varied enough for the mass to be estimated
};

template <typename T>
struct ControlOutput {
  Command<T> command{};
  ControllerStatus status = ControllerStatus::SafeLaw;
  Telemetry<T> telemetry{};
};

template <typename T, typename Dims>
class FlightController {
 public:
  using State = model::State<T>;
  using Input = model::Input<T>;
  using Solver = mpc::SqpSolver<T, Dims>;

  ROCKET_NOINLINE void configure(const mpc::OcpConfig<T>& ocp, const mpc::SqpSettings<T>& sqp,
                                 const ControllerSettings<T>& settings, const MonotonicClock& clock) {
    ocp_ = ocp;
    settings_ = settings;
    clock_ = clock;
    solver_.configure(ocp, sqp);
    params_ = model::model_parameters(ocp.vehicle);
    nav_.configure(settings.estimator, ocp.vehicle, settings.tick);
    reset();
  }

  // Pre-flight initialization, outside the control loop (no time budget): solves the OCP from a cold
  // guess at the expected initial state with up to `sqp_iterations` full-SQP iterations, so that the
  // first tick is already a warm-started real-time iteration. Returns the status of that solve; on
  // failure the controller stays uninitialized and the first step() starts cold.
  ROCKET_NOINLINE mpc::SqpStatus initialize(const State& x_expected, int sqp_iterations) {
    reset();
    if (check_measurement(x_expected, settings_) != MeasurementStatus::Valid) return mpc::SqpStatus::InvalidInput;
    if (estimating()) nav_.initialize(x_expected);  // the prior of the first fix
    solver_.cold_start(ocp_state(x_expected));
    const mpc::SqpStatus st = solver_.solve(ocp_state(x_expected), sqp_iterations);
    init_stats_ = solver_.stats();
    initialized_ = mpc::usable(st) && command_finite();
    if (initialized_ && settings_.mode == SolverMode::RealTimeIteration) {
      (void)solver_.prepare(ocp_state(x_expected));  // the first tick's feedback is already the first-order correction
    }
    return st;
  }

  // Forget the plan: the next step() starts cold.
  ROCKET_NOINLINE void reset() {
    initialized_ = false;
    failures_ = 0;
    good_ticks_ = 0;
    in_safe_law_ = false;
    plan_age_ = 0;
    have_prediction_ = false;
    have_last_valid_ = false;
    rejected_ = 0;
    nav_.reset();
    first_fix_ = true;
    reinit_started_ = false;
    reinit_ticks_ = 0;
    pending_prepare_ = false;
    pending_prediction_ = false;
  }

  // Test-only (firmware/common/fault_hook.hpp; an empty type in flight images): faults injected into the QPs.
  void set_fault_hook(const FaultHook& hook) { solver_.set_fault_hook(hook); }

  // Measurement to command: the first half of a tick. The loop sends the command, then calls prepare().
  ROCKET_NOINLINE ControlOutput<T> feedback(const State& measurement) {
    const std::uint64_t t_start = begin_tick();
    if (estimating()) return step_estimated(measurement, t_start);
    MeasurementStatus m = check_measurement(measurement, settings_);
    if (m == MeasurementStatus::Valid && have_last_valid_ && measurement == last_valid_) m = MeasurementStatus::Frozen;
    if (m == MeasurementStatus::Valid && !consistent_with_prediction(measurement)) m = MeasurementStatus::Inconsistent;
    if (m != MeasurementStatus::Valid) return step_unmeasured(m, t_start);
    return step_measured(measurement, t_start);
  }

  // The command of a tick whose measurement did not arrive (lost, late, sensor silent): flown like a rejected one.
  ROCKET_NOINLINE ControlOutput<T> feedback_without_measurement() {
    return step_unmeasured(MeasurementStatus::Missing, begin_tick());
  }

  // The second half of a tick, after the command went out: the plan moves one tick forward and is prepared
  // for the next measurement (advanced step: the QP at the predicted state), or the re-initialization takes
  // its next iterations; all from what the tick's budget has left. It begins with the prediction of the next
  // tick's state under the command sent. Does nothing without a feedback before it.
  ROCKET_NOINLINE PrepareReport<T> prepare() {
    PrepareReport<T> r;
    if (!pending_prepare_) return r;
    pending_prepare_ = false;
    const std::uint64_t t0 = clock_.now();
    predict_after_command();
    r.predicted = true;
    r.predicted_next = prediction_;
    if (filtering()) {
      r.estimate = nav_.estimate();
      r.mass_excited = nav_.mass_excited();
    }
    const int qp_before = budget_.qp_iterations;
    advance_plan();
    const bool budget_left = budget_.qp_iterations > 0 && !budget_.deadline.expired();
    if (!budget_left) {
      // Nothing left for a QP this tick: nothing is prepared, and the next feedback solves at its measurement.
    } else if (initialized_) {
      if (settings_.mode == SolverMode::RealTimeIteration && have_prediction_) {
        r.sqp_status = solver_.prepare(ocp_state(prediction_), budget_);
        r.refinements = solver_.stats().refinements;
        r.refinements_discarded = solver_.stats().refinements_discarded;
      }
    } else if (have_prediction_) {
      r.sqp_status = reinitialize_step();
    }
    r.reinitializing = !initialized_;
    r.qp_iterations = qp_before - budget_.qp_iterations;
    const std::uint64_t t1 = clock_.now();
    r.prepare_ns = elapsed(t0, t1);
    r.overrun = elapsed(tick_start_, t1) > tick_ns();
    return r;
  }

  // One whole tick: feedback(), then prepare() (for loops that do not send the command in between).
  ROCKET_NOINLINE ControlOutput<T> step(const State& measurement) { return with_preparation(feedback(measurement)); }
  ROCKET_NOINLINE ControlOutput<T> step_without_measurement() { return with_preparation(feedback_without_measurement()); }

  // Ticks that passed without this controller running (a lost frame the loop noticed from the tick count):
  // the filter (or the model's prediction) and the plan move forward under the last command, which the
  // actuators held. More than kMaxCoastTicks (0.5 s at 50 Hz; their filter predictions are work of the next
  // tick, docs/tick-contract.md): the estimate is forgotten and re-initialized from the next fix.
  static constexpr int kMaxCoastTicks = 25;
  ROCKET_NOINLINE void coast(int ticks) {
    if (ticks <= 0) return;
    predict_after_command();  // a feedback whose prepare() did not run: its own tick's prediction first
    if (ticks > kMaxCoastTicks) {
      nav_.reset();
      first_fix_ = true;
      have_prediction_ = false;
      initialized_ = false;
      return;
    }
    pending_prepare_ = false;
    for (int i = 0; i < ticks; ++i) {
      if (filtering()) {
        nav_.predict(last_command_);
      } else if (have_prediction_) {
        prediction_ = model::rk4_step<1>(prediction_, last_command_, params_, settings_.tick);
      }
    }
    if (filtering()) {  // the MPC's model takes the estimates once, for the whole gap
      apply_estimate();
      prediction_ = nav_.estimate().state;
    }
    if (initialized_ || reinit_started_) {  // the plan moves over the whole gap in one shift
      solver_.shift(static_cast<T>(ticks) * settings_.tick);
      plan_age_ += ticks;
    }
    have_prediction_ = have_prediction_ && prediction_.allFinite();
    // The next feedback finds nothing prepared at this state: it prepares at the measurement, a fallback.
  }

  const Solver& solver() const { return solver_; }
  // The OCP's state at vehicle state s: s and the command in flight, the last one returned (mpc/ocp_model.hpp).
  typename Solver::State ocp_state(const State& s) const { return Solver::Model::augment(s, last_command_); }
  const mpc::SqpStats<T>& initialization_stats() const { return init_stats_; }  // initialize()'s solve
  const nav::NavigationFilter<T>& navigation() const { return nav_; }
  const ControllerSettings<T>& settings() const { return settings_; }
  const mpc::OcpConfig<T>& ocp() const { return ocp_; }

 private:
  // No usable measurement this tick. While the controller flies its own solves, it solves around the
  // dead-reckoned state (the last prediction under the command flown), as on a measured tick; before its first
  // solve, or in the safe law, it flies the previous plan while that lasts, else the safe law, around that state.
  ControlOutput<T> step_unmeasured(MeasurementStatus why, std::uint64_t t_start) {
    ControlOutput<T> out;
    ++rejected_;
    if (initialized_ && !in_safe_law_ && have_prediction_) {
      const State x = prediction_;
      control(x, t_start, out);
      if (out.status != ControllerStatus::SafeLaw) out.status = ControllerStatus::InvalidMeasurement;
      out.telemetry.measurement = why;
      return out;
    }
    out.telemetry.measurement = why;
    out.status = ControllerStatus::InvalidMeasurement;
    out.telemetry.reinitializing = !initialized_;
    const State x = have_prediction_ ? prediction_ : last_valid_;
    const Input u = (initialized_ && !in_safe_law_ && !plan_exhausted()) ? plan_input() : safe_input(x);
    finish(out, u, x, t_start, clock_.now());
    pending_prepare_ = true;
    return out;
  }

  // Innovation gate: a plausible measurement far from the model's prediction of it (an outlier) is rejected,
  // unless max_rejected_ticks ticks in a row had none accepted (the prediction is then the stale one).
  bool consistent_with_prediction(const State& x) const {
    if (!have_prediction_ || rejected_ >= settings_.max_rejected_ticks) return true;
    for (int i = 0; i < model::kNx; ++i) {
      const T gate = settings_.innovation_gate[static_cast<std::size_t>(i)];
      if (gate > T(0) && !(std::fabs(x[i] - prediction_[i]) <= gate)) return false;
    }
    return true;
  }

  ControlOutput<T> step_measured(const State& measurement, std::uint64_t t_start) {
    ControlOutput<T> out;
    out.telemetry.measurement = MeasurementStatus::Valid;
    rejected_ = 0;
    last_valid_ = measurement;
    have_last_valid_ = true;
    control(measurement, t_start, out);
    return out;
  }

  bool estimating() const { return settings_.estimator.enabled; }

  // With the navigation filter: the measurement (its rows only) is checked, then corrects the filter unless
  // its innovation gate rejects it; the solver works from the filter's current estimate.
  ControlOutput<T> step_estimated(const State& z, std::uint64_t t_start) {
    const int rows = nav_.rows();
    MeasurementStatus m = check_measurement(z, settings_, rows);
    if (m == MeasurementStatus::Valid && have_last_valid_ && same_rows(z, last_valid_, rows)) {
      m = MeasurementStatus::Frozen;
    }
    T nis = T(0);
    if (m == MeasurementStatus::Valid) {
      if (!nav_.initialized()) nav_.initialize(prior_from(z));
      const bool accept_any = first_fix_ || rejected_ >= settings_.max_rejected_ticks;
      if (nav_.correct(z, accept_any) == nav::NavUpdate::Accepted) {
        first_fix_ = false;
        nis = nav_.nis();
      } else {
        m = MeasurementStatus::Inconsistent;
      }
    }
    ControlOutput<T> out;
    if (m != MeasurementStatus::Valid) {
      out = step_unmeasured(m, t_start);
    } else {
      rejected_ = 0;
      last_valid_ = z;
      have_last_valid_ = true;
      out.telemetry.measurement = MeasurementStatus::Valid;
      const State x = nav_.estimate().state;
      control(x, t_start, out);
    }
    out.telemetry.nis = nis;
    out.telemetry.nis_rows = m == MeasurementStatus::Valid ? rows : 0;
    return out;
  }

  // The filter's prior from a first measurement: its rows, the rest zero (their initial_std covers that).
  State prior_from(const State& z) const {
    State x = State::Zero();
    for (int i = 0; i < nav_.rows(); ++i) x[i] = z[i];
    return x;
  }

  static bool same_rows(const State& a, const State& b, int rows) {
    for (int i = 0; i < rows; ++i) {
      if (!(a[i] == b[i])) return false;
    }
    return true;
  }

  // The command from state x (a measurement, or the dead-reckoned state): the feedback solve, the fallbacks
  // of a failed one. Re-initializing: the safe law (the re-initialization runs in prepare()).
  void control(const State& x, std::uint64_t t_start, ControlOutput<T>& out) {
    pending_prepare_ = true;
    if (!initialized_) {
      out.status = ControllerStatus::SafeLaw;
      out.telemetry.reinitializing = true;
      out.telemetry.sqp_status = mpc::SqpStatus::NotPrepared;
      finish(out, safe_input(x), x, t_start, clock_.now());
      return;
    }
    mpc::SqpStatus st;
    if (settings_.mode == SolverMode::RealTimeIteration) {
      if (!solver_.prepared()) {
        // Nothing prepared (its preparation failed, or ticks were coasted): prepare at x, within the budget.
        const mpc::SqpStatus p = solver_.prepare(ocp_state(x), budget_);
        st = mpc::usable(p) ? solver_.feedback(ocp_state(x), budget_) : p;
        out.telemetry.feedback_qp = true;
      } else {
        st = solver_.feedback(ocp_state(x), budget_);
        out.telemetry.feedback_qp = solver_.stats().feedback_qp;
      }
    } else {
      st = solver_.solve(ocp_state(x), budget_);
    }
    const std::uint64_t t_feedback = clock_.now();
    out.telemetry.sqp_status = st;

    Input u;
    if (mpc::usable(st) && command_finite()) {
      failures_ = 0;
      plan_age_ = 0;
      u = solver_.inputs()[0];
      if (in_safe_law_ && ++good_ticks_ < settings_.recovery_ticks) {
        out.status = ControllerStatus::SafeLaw;
        u = safe_input(x);
      } else {
        in_safe_law_ = false;
        out.status = (st == mpc::SqpStatus::Solved) ? ControllerStatus::Optimal : ControllerStatus::SuboptimalSolve;
      }
    } else {
      ++failures_;
      good_ticks_ = 0;
      if (failures_ > settings_.max_consecutive_failures || plan_exhausted() || in_safe_law_) {
        in_safe_law_ = true;
        out.status = ControllerStatus::SafeLaw;
        u = safe_input(x);
        start_reinitialization();
      } else {
        out.status = ControllerStatus::PreviousPlan;
        u = plan_input();  // the last plan, already shifted to this tick
      }
    }
    finish(out, u, x, t_start, t_feedback);
  }

  // The re-initialization starts over at the next preparation (from a cold guess).
  void start_reinitialization() {
    initialized_ = false;
    reinit_started_ = false;
    reinit_ticks_ = 0;
  }

  // One tick's share of the re-initialization, at the predicted state of the next tick: the first from a
  // cold guess, then from the shifted iterate, settings.reinit_sqp_iterations full-SQP iterations within
  // the tick's budget. Done (the MPC flies from the next tick) once the KKT residual is below reinit_kkt,
  // or after max_reinit_ticks ticks with a usable plan; the plan is then prepared with what is left.
  mpc::SqpStatus reinitialize_step() {
    if (!reinit_started_) {
      solver_.cold_start(ocp_state(prediction_));
      reinit_started_ = true;
      reinit_ticks_ = 0;
      plan_age_ = 0;
    }
    ++reinit_ticks_;
    const mpc::SqpStatus st = solver_.solve(ocp_state(prediction_), budget_, settings_.reinit_sqp_iterations);
    const bool converged = st == mpc::SqpStatus::Solved ||
                           (solver_.has_duals() && solver_.stats().kkt <= settings_.reinit_kkt && reinit_ticks_ > 1);
    if (mpc::usable(st) && command_finite() && (converged || reinit_ticks_ >= settings_.max_reinit_ticks)) {
      initialized_ = true;
      plan_age_ = 0;
      failures_ = 0;
      if (settings_.mode == SolverMode::RealTimeIteration && budget_.qp_iterations > 0 && !budget_.deadline.expired()) {
        (void)solver_.prepare(ocp_state(prediction_), budget_);
      }
    }
    return st;
  }

  // Opens a tick: its start time and its work budget. A loop that skipped the last tick's prepare() gets its
  // prediction here (on this tick's measurement-to-command path: the cost of not preparing).
  std::uint64_t begin_tick() {
    const std::uint64_t t_start = clock_.now();
    predict_after_command();
    budget_ = mpc::WorkBudget{};
    budget_.qp_iterations = settings_.tick_qp_iterations;
    budget_.sqp_iterations = settings_.tick_sqp_iterations;
    budget_.deadline = deadline(t_start);
    pending_prepare_ = false;
    tick_start_ = t_start;
    return t_start;
  }

  ControlOutput<T> with_preparation(ControlOutput<T> out) {
    const PrepareReport<T> r = prepare();
    if (r.predicted) {
      out.telemetry.predicted_next = r.predicted_next;
      out.telemetry.estimate = r.estimate;
      out.telemetry.mass_excited = r.mass_excited;
    }
    out.telemetry.prepare_ns = r.prepare_ns;
    out.telemetry.tick_qp_iterations = settings_.tick_qp_iterations - budget_.qp_iterations;
    out.telemetry.tick_sqp_iterations = settings_.tick_sqp_iterations - budget_.sqp_iterations;
    out.telemetry.total_ns = elapsed(tick_start_, clock_.now());
    out.telemetry.overrun = out.telemetry.total_ns > tick_ns();
    return out;
  }

  // [ns] from a to b; 0 when the clock went backwards (a jump), never a wrapped-around huge value.
  static std::uint64_t elapsed(std::uint64_t a, std::uint64_t b) { return b >= a ? b - a : 0U; }

  std::uint64_t tick_ns() const { return static_cast<std::uint64_t>(static_cast<double>(settings_.tick) * 1e9); }

  Deadline deadline(std::uint64_t t_start) const {
    Deadline d;
    d.clock = clock_;
    d.active = settings_.budget_ns > 0 && clock_.valid();
    d.at_ns = t_start + settings_.budget_ns;
    return d;
  }

  // The previous plan covers N h seconds from its solve.
  bool plan_exhausted() const {
    return static_cast<T>(plan_age_ + 1) * settings_.tick > static_cast<T>(Dims::horizon) * ocp_.interval;
  }

  bool command_finite() const { return solver_.inputs()[0].allFinite(); }

  Input plan_input() const { return solver_.inputs()[0]; }

  Input safe_input(const State& s) const { return mpc::safe_law(s, ocp_.vehicle, ocp_.pad_x(), mpc::SafeLawGains<T>{}); }

  // The plan (or the re-initialization's iterate) moves one tick forward whether or not this tick solved.
  void advance_plan() {
    if (!initialized_ && !reinit_started_) return;
    solver_.shift(settings_.tick);
    ++plan_age_;
  }

  // Clamp to the actuator box (a NaN becomes the hover command), fill telemetry. The prediction of the next
  // tick's state from (x, u) waits for prepare(): it is not on the measurement-to-command path.
  void finish(ControlOutput<T>& out, Input u, const State& x, std::uint64_t t_start, std::uint64_t t_feedback) {
    if (!u.allFinite()) u << ocp_.hover_thrust(), T(0);
    mpc::clamp_to_actuators(u, ocp_.vehicle);
    out.command.thrust = u[gen::kThrust];
    out.command.nozzle = u[gen::kNozzle];
    last_command_ = u;
    const auto& stats = solver_.stats();
    out.telemetry.sqp_iterations = stats.sqp_iterations;
    out.telemetry.qp_iterations = stats.qp_iterations;
    out.telemetry.feedback_qp_iterations = settings_.tick_qp_iterations - budget_.qp_iterations;
    out.telemetry.qp_status = stats.qp_status;
    out.telemetry.kkt = stats.kkt;
    out.telemetry.cost = stats.objective;
    out.telemetry.consecutive_failures = failures_;
    out.telemetry.consecutive_rejected = rejected_;
    fed_back_state_ = x;
    pending_prediction_ = true;
    out.telemetry.feedback_ns = elapsed(t_start, t_feedback);
    out.telemetry.total_ns = out.telemetry.feedback_ns;
    out.telemetry.overrun = out.telemetry.feedback_ns > tick_ns();
  }

  // The state expected at the next tick under the command just sent (last_command_): the filter flies it one
  // tick forward and the MPC's model takes its estimates, or the model flies the state the command was
  // computed from. Once per feedback.
  void predict_after_command() {
    if (!pending_prediction_) return;
    pending_prediction_ = false;
    if (filtering()) {
      predict_with_filter(last_command_);
    } else {
      prediction_ = model::rk4_step<1>(fed_back_state_, last_command_, params_, settings_.tick);
    }
    have_prediction_ = prediction_.allFinite();
  }

  bool filtering() const { return estimating() && nav_.initialized(); }

  // The filter flies command u one tick forward; the MPC's model takes its new estimates.
  void predict_with_filter(const Input& u) {
    nav_.predict(u);
    apply_estimate();
    prediction_ = nav_.estimate().state;
  }

  // Offset-free MPC: the prediction model carries the estimated mass and disturbance; a formulation that
  // tracks the hover input (landing) tracks the steady hover against that disturbance instead.
  void apply_estimate() {
    const nav::NavEstimate<T>& e = nav_.estimate();
    model::VehicleParams<T> v = ocp_.vehicle;
    v.mass = e.mass;
    State x_ref = ocp_.state_reference;
    Input u_ref = ocp_.input_reference;
    if (ocp_.input_reference[gen::kThrust] > T(0)) {
      const mpc::SteadyState<T> hover = mpc::steady_hover(v, e.disturbance);
      x_ref[gen::kAlpha] = hover.alpha;
      u_ref << hover.thrust, hover.nozzle;
    }
    solver_.set_model(e.mass, e.disturbance, x_ref, u_ref);
    params_ = model::model_parameters(v, e.disturbance);
  }

  Solver solver_{};
  mpc::OcpConfig<T> ocp_{};
  ControllerSettings<T> settings_{};
  MonotonicClock clock_{};
  model::ModelParams<T> params_ = model::ModelParams<T>::Zero();  // the model of predicted_next
  nav::NavigationFilter<T> nav_{};
  bool first_fix_ = true;             // the filter has not yet taken a measurement (its gate is not applied)
  Input last_command_ = Input::Zero();  // [N, rad] the last command returned (held by the actuators)
  State last_valid_ = State::Zero();
  State prediction_ = State::Zero();  // model prediction of this tick's state, from the last tick and its command
  State fed_back_state_ = State::Zero();  // the state the last command was computed from
  bool pending_prediction_ = false;   // a command went out; its prediction (predict_after_command) has not run
  bool have_prediction_ = false;
  bool have_last_valid_ = false;
  int rejected_ = 0;                  // ticks in a row without an accepted measurement
  bool initialized_ = false;         // the MPC flies (else: re-initializing under the safe law)
  bool reinit_started_ = false;      // the re-initialization has its cold guess
  int reinit_ticks_ = 0;             // preparations spent re-initializing
  bool pending_prepare_ = false;     // a feedback ran; its prepare() has not
  mpc::WorkBudget budget_{};         // what is left of this tick's work
  std::uint64_t tick_start_ = 0;     // [ns] clock at this tick's feedback
  mpc::SqpStats<T> init_stats_{};    // of initialize()'s solve
  bool in_safe_law_ = false;
  int failures_ = 0;
  int good_ticks_ = 0;
  int plan_age_ = 0;  // ticks since the last usable solve
};

}  // namespace rocket::app
