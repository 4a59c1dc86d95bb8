#pragma once
// Options of the fixed-tick flight controller (the app around the SQP).

#include <array>
#include <cstdint>

#include "firmware/nav/estimator_settings.hpp"

namespace rocket::app {

enum class SolverMode : std::uint8_t {
  RealTimeIteration,  // feedback(x0), then shift + prepare for the next tick (one QP; a refinement where the plan moves)
  FullSqp,            // SQP to convergence every tick, within the iteration cap and time budget
};

template <typename T>
struct ControllerSettings {
  SolverMode mode = SolverMode::RealTimeIteration;
  T tick = T(0.02);                   // [s] control period (50 Hz)
  // The tick's work budget (docs/tick-contract.md), shared by every solve of one tick: feedback, its
  // fallback QP, retries, preparation and re-initialization.
  int tick_qp_iterations = 20;        // IPM iterations per tick, summed over all its QPs
  int tick_sqp_iterations = 10;       // full mode: SQP iterations per tick
  std::uint64_t budget_ns = 0;        // [ns] wall clock per tick, checked between IPM iterations (0: none)
  int init_sqp_iterations = 30;       // initialize() (pre-flight, no budget): full-SQP iterations from the cold guess
  // Re-initialization (no initialize(), after the safe law, after a reset): the safe law flies while the
  // preparation phase of each tick takes reinit_sqp_iterations full-SQP iterations (within the tick's
  // budget) from a cold guess at the predicted state, until the KKT residual is below reinit_kkt or
  // max_reinit_ticks ticks have passed with a usable plan.
  int reinit_sqp_iterations = 2;
  T reinit_kkt = T(1e-3);
  int max_reinit_ticks = 50;
  int max_consecutive_failures = 5;   // failed ticks flown on the previous plan before the safe law
  int recovery_ticks = 1;             // good ticks needed to leave the safe law
  // Measurement plausibility limits (beyond: rejected, never passed to the solver).
  T max_abs_position = T(1e5);        // [m]
  T max_abs_attitude = T(3.2);        // [rad]
  T max_abs_velocity = T(1e3);        // [m/s]
  T max_abs_rate = T(50);             // [rad/s]
  // Innovation gate (without the navigation filter): |measurement - prediction| per component
  // [m, m, rad, m/s, m/s, rad/s] beyond which a plausible measurement is rejected as an outlier (0: that component unchecked). Wide against sensor noise
  // and one tick of model error; after max_rejected_ticks ticks in a row without an accepted measurement the
  // next plausible one is accepted whatever the gate says.
  std::array<T, 6> innovation_gate = {T(10), T(10), T(0.3), T(5), T(5), T(1)};
  int max_rejected_ticks = 10;
  // Navigation filter run before the solver (off: the measurement is the state). When on, its own innovation
  // gate replaces innovation_gate, and its disturbance and mass estimates enter the MPC's prediction model.
  nav::EstimatorSettings<T> estimator{};
};

}  // namespace rocket::app
