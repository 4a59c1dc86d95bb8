// Realistic benchmark inputs: the reference landing flown in closed loop (firmware flight controller, RTI,
// RK4 plant, 50 Hz) and the controller captured at fixed ticks. A sample holds the SQP solver right after
// the tick at time t (shifted and prepared for the next tick) and the measurement of that next tick, so
// feedback(), the QP, the Riccati recursion and full solves can be timed on exactly what the loop solves.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "firmware/app/flight_controller.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::microbench {

inline constexpr double kTickRateHz = 50.0;  // the reference control rate
inline const std::vector<double>& sample_times() {  // [s] ticks at which the controller is captured
  static const std::vector<double> t = {2.0, 10.0, 20.0};
  return t;
}

template <typename T, typename Dims>
struct Sample {
  using Solver = mpc::SqpSolver<T, Dims>;
  double t = 0.0;                        // [s] tick time in the flight
  std::unique_ptr<Solver> solver;        // after the tick at t: shifted, prepared
  typename Solver::State x_next;         // OCP state at t + 1 / kTickRateHz: the measurement, the command sent
  int qp_iterations = 0;                 // IPM iterations of the tick at t
  bool reached = false;                  // the flight reached t (false: captured at its last tick)
};

// Flies the reference landing with FlightController<T, Dims> (settings as the "rti" controller of
// rocketsim) and captures the solver at each of `times` (ascending).
template <typename T, typename Dims>
std::vector<Sample<T, Dims>> fly_reference(const std::vector<double>& times) {
  const sim::Scenario sc = sim::reference_scenario();
  const mpc::OcpConfig<T> ocp = sim::ocp_config_from_scenario<T>(sc, true);
  app::ControllerSettings<T> settings;
  settings.tick = static_cast<T>(1.0 / kTickRateHz);
  auto fc = std::make_unique<app::FlightController<T, Dims>>();
  fc->configure(ocp, mpc::SqpSettings<T>{}, settings, MonotonicClock{});
  (void)fc->initialize(sc.initial.state.template cast<T>(), settings.init_sqp_iterations);
  std::unique_ptr<sim::Plant> plant = sim::make_plant("rk4", sc);
  const double period = 1.0 / kTickRateHz;
  std::vector<Sample<T, Dims>> out;
  std::size_t next = 0;
  for (long k = 0; next < times.size(); ++k) {
    const double t = static_cast<double>(k) * period;
    const app::ControlOutput<T> o = fc->step(plant->state().template cast<T>());
    plant->advance(sim::Vec2(static_cast<double>(o.command.thrust), static_cast<double>(o.command.nozzle)), period);
    const bool over = plant->touchdown().has_value();
    if (std::fabs(t - times[next]) < 0.5 * period || over) {
      Sample<T, Dims> s;
      s.t = t;
      s.solver = std::make_unique<mpc::SqpSolver<T, Dims>>(fc->solver());
      s.x_next = fc->ocp_state(plant->state().template cast<T>());
      s.qp_iterations = o.telemetry.qp_iterations;
      s.reached = !over || std::fabs(t - times[next]) < 0.5 * period;
      out.push_back(std::move(s));
      ++next;
      if (over) {
        while (next < times.size()) {  // the flight ended: the remaining samples repeat the last tick
          Sample<T, Dims> r;
          r.t = t;
          r.solver = std::make_unique<mpc::SqpSolver<T, Dims>>(fc->solver());
          r.x_next = fc->ocp_state(plant->state().template cast<T>());
          r.qp_iterations = o.telemetry.qp_iterations;
          out.push_back(std::move(r));
          ++next;
        }
      }
    }
  }
  return out;
}

// The captured sample for time t (the nearest).
template <typename T, typename Dims>
const Sample<T, Dims>& sample_at(const std::vector<Sample<T, Dims>>& samples, double t) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (std::fabs(samples[i].t - t) < std::fabs(samples[best].t - t)) best = i;
  }
  return samples[best];
}

}  // namespace rocket::microbench
