// The one translation unit of the bench runner that instantiates the firmware (double, landing dims).
#include "host_sim/bench/bench_controller.hpp"

#include <time.h>

#include "firmware/app/flight_controller.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "host_sim/instances/landing_f64.hpp"
#include "host_sim/scenario/estimator_mapping.hpp"
#include "host_sim/sim/fault_schedule.hpp"

namespace rocket::sim::bench {

namespace {

std::uint64_t monotonic_now_ns(void*) {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

}  // namespace

struct BenchController::Impl {
  app::FlightController<double, mpc::LandingOcpDims> fc;
  bool with_clock = true;
  FaultsConfig faults;   // the scenario's [faults]
  double t = -1.0;       // [s] flight time of the tick in progress (-1: before the flight)
  static QpFault next_qp(void* self) {
    const auto* me = static_cast<const Impl*>(self);
    return me->t < 0.0 ? QpFault::None : qp_fault_at(me->faults, me->t);
  }
};

BenchController::BenchController(bool with_clock) : impl_(std::make_unique<Impl>()) {
  impl_->with_clock = with_clock;
}

BenchController::~BenchController() = default;

bool BenchController::reset(const Scenario& scenario, double tick_s) {
  const mpc::OcpConfig<double> ocp = ocp_config_from_scenario<double>(scenario, true);
  app::ControllerSettings<double> settings;
  settings.mode = app::SolverMode::RealTimeIteration;
  settings.tick = tick_s;
  settings.estimator = estimator_settings_from_scenario<double>(scenario.estimator);
  MonotonicClock clock;
  if (impl_->with_clock) clock.now_ns = &monotonic_now_ns;
  impl_->fc.configure(ocp, mpc::SqpSettings<double>{}, settings, clock);
  impl_->faults = scenario.faults;
  impl_->t = -1.0;
  FaultHook hook;
  hook.next_qp = &Impl::next_qp;
  hook.context = impl_.get();
  impl_->fc.set_fault_hook(hook);
  return mpc::usable(impl_->fc.initialize(scenario.initial.state, settings.init_sqp_iterations));
}

BenchTick BenchController::step(double t, const std::optional<Vec6>& measurement) {
  impl_->t = t;
  const app::ControlOutput<double> o = measurement ? impl_->fc.step(*measurement) : impl_->fc.step_without_measurement();
  BenchTick b;
  b.thrust = o.command.thrust;
  b.nozzle = o.command.nozzle;
  b.feedback_ns = o.telemetry.feedback_ns;
  b.prepare_ns = o.telemetry.prepare_ns;
  b.step_ns = o.telemetry.total_ns;
  b.qp_iterations = o.telemetry.qp_iterations;
  b.tick_qp_iterations = o.telemetry.tick_qp_iterations;
  b.status = app::to_string(o.status);
  return b;
}

}  // namespace rocket::sim::bench
