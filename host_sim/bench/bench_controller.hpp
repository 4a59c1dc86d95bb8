// The firmware flight controller (FlightController<double, LandingOcpDims>, RTI mode) as the benchmarks
// drive it: one step() per tick, with its own telemetry split into feedback (measurement -> command) and
// prepare (shift + linearization for the next tick). Kept behind a pointer so that only
// bench_controller.cpp instantiates the firmware templates.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "host_sim/common/types.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim::bench {

// What one step() did.
struct BenchTick {
  double thrust = 0.0;             // [N] command (clamped to the actuator box by the controller)
  double nozzle = 0.0;             // [rad]
  std::uint64_t feedback_ns = 0;   // [ns] measurement -> command (controller telemetry)
  std::uint64_t prepare_ns = 0;    // [ns] shift + prepare for the next tick, after the command
  std::uint64_t step_ns = 0;       // [ns] whole step() (controller telemetry)
  int qp_iterations = 0;           // IPM iterations of the QP behind this tick's command
  int tick_qp_iterations = 0;      // IPM iterations of the whole tick (feedback and preparation)
  const char* status = "";         // app::ControllerStatus name ("optimal", ...), static storage
};

class BenchController {
 public:
  // with_clock = false gives the controller no clock (telemetry times stay 0): the step then executes
  // exactly the same instructions on every run (callgrind counts).
  explicit BenchController(bool with_clock = true);
  ~BenchController();
  BenchController(const BenchController&) = delete;
  BenchController& operator=(const BenchController&) = delete;

  // Configures from the scenario ([vehicle], [target], [formulation.landing]) for ticks of `tick_s` [s] and
  // runs the pre-flight initialization at the scenario's initial state (untimed, outside any tick).
  // Returns false when the initialization did not produce a usable plan (the first step then starts cold).
  bool reset(const Scenario& scenario, double tick_s);

  // The tick at flight time t [s] (the scenario's QP faults of that time reach the controller through its
  // fault hook); measurement empty: it did not arrive (a measurement fault).
  BenchTick step(double t, const std::optional<Vec6>& measurement);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rocket::sim::bench
