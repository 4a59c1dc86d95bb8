// The host adapter template behind mpc_controller.hpp (one translation unit per instantiation, to keep
// compile time and memory down).
#pragma once

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "firmware/app/flight_controller.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "host_sim/scenario/estimator_mapping.hpp"
#include "host_sim/sim/controller.hpp"
#include "host_sim/sim/fault_schedule.hpp"

namespace rocket::sim::detail {

inline std::uint64_t steady_now_ns(void*) {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count());
}

template <typename T, typename Dims>
class MpcController final : public Controller {
 public:
  MpcController(std::string name, app::SolverMode mode, bool landing)
      : name_(std::move(name)), mode_(mode), landing_(landing), fc_(std::make_unique<Flight>()) {}

  void reset(const Scenario& scenario) override {
    const mpc::OcpConfig<T> ocp = ocp_config_from_scenario<T>(scenario, landing_);
    app::ControllerSettings<T> settings;
    settings.mode = mode_;
    if (mode_ == app::SolverMode::FullSqp) {  // to convergence every tick: the full mode's own budget
      settings.tick_sqp_iterations = mpc::SqpSettings<T>{}.max_iterations;
      settings.tick_qp_iterations = 1000;
    }
    settings.tick = static_cast<T>(1.0 / scenario.simulation.rate_hz);
    settings.estimator = estimator_settings_from_scenario<T>(scenario.estimator);
    // The scenario's [faults] reach the controller through its clock and its fault hook only.
    faults_ = scenario.faults;
    fault_clock_ = FaultClock(faults_);
    MonotonicClock clock;
    clock.now_ns = &faulty_now_ns;
    clock.context = this;
    fc_->configure(ocp, mpc::SqpSettings<T>{}, settings, clock);
    FaultHook hook;
    hook.next_qp = &next_qp_fault;
    hook.context = this;
    fc_->set_fault_hook(hook);
    // Pre-flight: the plan for the expected start state is solved before the first tick.
    tick_t_ = -1.0;  // before the flight: no tick's faults apply
    (void)fc_->initialize(scenario.initial.state.template cast<T>(), settings.init_sqp_iterations);
  }

  // The command (feedback); the simulator calls prepare() once it has gone out.
  ControllerOutput step(double t, const Vec6& measurement) override {
    begin_tick(t);
    return output(fc_->feedback(measurement.cast<T>()));
  }

  std::optional<ControllerOutput> step_without_measurement(double t) override {
    begin_tick(t);
    return output(fc_->feedback_without_measurement());
  }

  bool prepare(double /*t*/, ControllerOutput& out) override {
    const app::PrepareReport<T> r = fc_->prepare();
    out.iterations += r.qp_iterations;
    out.refinements = r.refinements;
    out.refinements_discarded = r.refinements_discarded;
    out.qp_at_cap = out.qp_at_cap || stopped_at_cap(r.sqp_status);
    if (r.predicted) {
      out.predicted_next = r.predicted_next.template cast<double>();
      if (out.estimator) {
        out.estimator->disturbance = r.estimate.disturbance.template cast<double>();
        out.estimator->mass = static_cast<double>(r.estimate.mass);
        out.estimator->mass_excited = r.mass_excited;
      }
    }
    return r.overrun;
  }

  std::string name() const override { return name_; }

 private:
  using Flight = app::FlightController<T, Dims>;

  static std::uint64_t faulty_now_ns(void* self) {
    return static_cast<MpcController*>(self)->fault_clock_.read(steady_now_ns(nullptr));
  }
  static QpFault next_qp_fault(void* self) {
    const auto* me = static_cast<const MpcController*>(self);
    return me->tick_t_ < 0.0 ? QpFault::None : qp_fault_at(me->faults_, me->tick_t_);
  }

  static bool stopped_at_cap(mpc::SqpStatus s) {
    return s == mpc::SqpStatus::QpMaxIterations || s == mpc::SqpStatus::BudgetExhausted;
  }

  void begin_tick(double t) {
    tick_t_ = t;
    fault_clock_.begin_tick(t);
  }

  ControllerOutput output(const app::ControlOutput<T>& o) const {
    ControllerOutput out;
    out.thrust = static_cast<double>(o.command.thrust);
    out.nozzle = static_cast<double>(o.command.nozzle);
    out.status = app::to_string(o.status);
    out.iterations = o.telemetry.feedback_qp_iterations;  // prepare() adds the preparation's
    out.solve_us = static_cast<double>(o.telemetry.feedback_ns) * 1e-3;
    out.cost = static_cast<double>(o.telemetry.cost);
    out.kkt = static_cast<double>(o.telemetry.kkt);
    out.overrun = o.telemetry.overrun;
    out.feedback_fallback = o.telemetry.feedback_qp;
    // On the tangential path the status is the prepared QP's, counted at its own preparation.
    out.qp_at_cap = o.telemetry.feedback_qp && stopped_at_cap(o.telemetry.sqp_status);
    if (fc_->settings().estimator.enabled) {
      EstimatorTelemetry e;
      e.nis = static_cast<double>(o.telemetry.nis);
      e.nis_rows = o.telemetry.nis_rows;
      out.estimator = e;  // the estimates for the next tick: prepare()
    }
    return out;
  }

  std::string name_;
  app::SolverMode mode_;
  bool landing_;
  std::unique_ptr<Flight> fc_;  // large (the whole static solver state): kept off the stack
  FaultsConfig faults_;
  FaultClock fault_clock_{FaultsConfig{}};
  double tick_t_ = -1.0;  // [s] time of the tick in progress (-1: before the flight)
};


}  // namespace rocket::sim::detail
