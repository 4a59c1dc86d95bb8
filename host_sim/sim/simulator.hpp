// The closed-loop simulator: at every control tick measure (true state + optional noise), call the controller
// (timed with std::chrono::steady_clock), check the command, hold it on the plant for one control period, log;
// stop at touchdown, simulation.t_max or divergence.
//
// Command path: controller output -> non-finite components: counted, the previous applied command is held
// (initially [vehicle.thrust_min, 0]) -> outside the [vehicle] limits by more than kCommandBoundsTolerance of
// the input range: counted -> clamped to the [vehicle] limits -> delayed by disturbance.delay_ticks ->
// actuator errors (thrust_scale, thrust_bias, nozzle_bias) -> the plant clamps to its [plant] limits.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/plant/plant.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/controller.hpp"
#include "host_sim/sim/report.hpp"

namespace rocket::sim {

// Relative tolerance (of thrust_max - thrust_min, of 2 nozzle_max) before a command counts as out of bounds.
inline constexpr double kCommandBoundsTolerance = 1.0e-6;

// One control tick.
struct TickRecord {
  double t = 0.0;                      // [s] tick time
  Vec6 state = Vec6::Zero();           // true state at t
  Vec6 measurement = Vec6::Zero();     // what the controller received
  Vec2 command = Vec2::Zero();         // [N, rad] raw controller output
  Vec2 applied = Vec2::Zero();         // [N, rad] command the plant held over [t, t + 1/rate)
  bool nonfinite = false;              // command had a NaN / inf component
  bool out_of_bounds = false;          // finite command outside the [vehicle] limits
  bool plant_clamped = false;          // the plant clamped the command to its actuator limits
  std::optional<Vec6> predicted_next;  // controller's prediction of the state at t + 1/rate
  std::string status;
  int iterations = 0;
  double step_us = 0.0;      // [us] wall time of the tick's computation: feedback_us + prepare_us
  double feedback_us = 0.0;  // [us] wall time of Controller::step (measurement -> command)
  double prepare_us = 0.0;   // [us] wall time of Controller::prepare (after the command)
  bool feedback_fallback = false;  // the controller's command needed a QP at the measurement
  double solver_us = 0.0;  // [us] controller-reported solver time (NaN = not reported)
  double cost = 0.0;
  double kkt = 0.0;
  double lowest_point = 0.0;  // [m] lowest-point height at t
  bool overrun = false;       // the controller's own clock reported this tick late
};

struct SimulationOptions {
  bool record_log = true;                          // keep every TickRecord in SimulationResult::log
  std::function<void(const TickRecord&)> on_tick;  // called after every tick (optional)
  std::string controller_name;                     // for the report; defaults to controller.name()
  std::string plant_name;                          // for the report; defaults to plant.name()
  std::string scenario_file;                       // for the report
};

struct SimulationResult {
  SimulationReport report;
  std::vector<TickRecord> log;  // one record per tick (empty unless record_log)
};

// Runs one landing: resets the controller with the scenario and the plant to (0, initial.state), then ticks
// at simulation.rate_hz. The plant must already carry the scenario's disturbance forces (see make_plant).
SimulationResult simulate(const Scenario& scenario, Controller& controller, Plant& plant,
                          const SimulationOptions& options = {});

}  // namespace rocket::sim
