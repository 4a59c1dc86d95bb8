// The host adapter template behind mpc_controller.hpp (one translation unit per instantiation, to keep
// compile time and memory down).
#pragma once

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "firmware/app/flight_controller.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "host_sim/sim/controller.hpp"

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
    settings.tick = static_cast<T>(1.0 / scenario.simulation.rate_hz);
    MonotonicClock clock;
    clock.now_ns = &steady_now_ns;
    fc_->configure(ocp, mpc::SqpSettings<T>{}, settings, clock);
    // Pre-flight: the plan for the expected start state is solved before the first tick.
    (void)fc_->initialize(scenario.initial.state.template cast<T>(), settings.init_sqp_iterations);
  }

  ControllerOutput step(double /*t*/, const Vec6& measurement) override {
    const model::State<T> x = measurement.cast<T>();
    const app::ControlOutput<T> o = fc_->step(x);
    ControllerOutput out;
    out.thrust = static_cast<double>(o.command.thrust);
    out.nozzle = static_cast<double>(o.command.nozzle);
    out.status = app::to_string(o.status);
    out.iterations = o.telemetry.qp_iterations;
    out.solve_us = static_cast<double>(o.telemetry.feedback_ns) * 1e-3;
    out.predicted_next = o.telemetry.predicted_next.template cast<double>();
    out.cost = static_cast<double>(o.telemetry.cost);
    out.kkt = static_cast<double>(o.telemetry.kkt);
    return out;
  }

  std::string name() const override { return name_; }

 private:
  using Flight = app::FlightController<T, Dims>;
  std::string name_;
  app::SolverMode mode_;
  bool landing_;
  std::unique_ptr<Flight> fc_;  // large (the whole static solver state): kept off the stack
};


}  // namespace rocket::sim::detail
