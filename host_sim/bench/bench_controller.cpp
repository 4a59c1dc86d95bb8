// The one translation unit of the bench runner that instantiates the firmware (double, landing dims).
#include "host_sim/bench/bench_controller.hpp"

#include <time.h>

#include "firmware/app/flight_controller.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "host_sim/instances/landing_f64.hpp"
#include "host_sim/scenario/estimator_mapping.hpp"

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
  return mpc::usable(impl_->fc.initialize(scenario.initial.state, settings.init_sqp_iterations));
}

BenchTick BenchController::step(const Vec6& measurement) {
  const app::ControlOutput<double> o = impl_->fc.step(measurement);
  BenchTick t;
  t.thrust = o.command.thrust;
  t.nozzle = o.command.nozzle;
  t.feedback_ns = o.telemetry.feedback_ns;
  t.prepare_ns = o.telemetry.prepare_ns;
  t.step_ns = o.telemetry.total_ns;
  t.qp_iterations = o.telemetry.qp_iterations;
  t.status = app::to_string(o.status);
  return t;
}

}  // namespace rocket::sim::bench
