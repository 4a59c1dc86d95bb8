#pragma once
// The landing formulation flown on the flight targets: the mission's landing OCP (same rows, same nozzle-rate
// state) over a 6 s horizon on fewer, longer intervals (compile-time N = 20, h = 0.3 s), to fit the Cortex-M7
// tick budget: with the lateral-speed rows and the nozzle-rate state (nx 7, 5 rows) an IPM iteration of the
// N = 30 QP cost 0.62 M instructions on the M7 and its worst tick at B = 7 5.8 M (N = 24: 4.7 M); N = 20 lands the
// reference landing the same (docs/targets.md) at 0.415 M per iteration.
// Shared by the target images and by the host's native twin of the PIL run (host_sim/pil/).

#include "firmware/app/controller_settings.hpp"
#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/sqp_settings.hpp"

#ifndef ROCKET_TARGET_HORIZON
#define ROCKET_TARGET_HORIZON 20
#endif
#ifndef ROCKET_TARGET_HORIZON_S
#define ROCKET_TARGET_HORIZON_S 6  // [s] horizon length N h (0: the mission's)
#endif
#ifndef ROCKET_TARGET_SUBSTEPS
#define ROCKET_TARGET_SUBSTEPS 1
#endif

namespace rocket::targets {

inline constexpr int kTargetHorizon = ROCKET_TARGET_HORIZON;    // N shooting intervals
inline constexpr int kTargetSubsteps = ROCKET_TARGET_SUBSTEPS;  // M RK4 substeps per interval

// The previous nozzle command only (NR = 1): on a scalar FPU each state costs, the host's second (SIMD layout,
// mpc/ocp_dims.hpp) would not pay. So the mission's thrust-rate weight is not flown here (target_landing_config).
inline constexpr int kTargetRateStates = 1;

// [m] height reference. The mission's (-150 m) pulls harder to win back the fuel its thrust-rate weight costs;
// without that weight, at -150 m this formulation's RTI QP ran 665 of the reference landing's 1 237 ticks to the
// tick's budget (the Cortex-M7 image), at -80 m none.
inline constexpr double kTargetHeightReference = -80.0;

// No RTI refinement: a tick's B = 6 IPM iterations leave no room for it, so its storage (a copy of the plan,
// the duals and the Riccati gains) is left out.
inline constexpr bool kTargetRtiRefinement = false;

using TargetLandingDims =
    mpc::OcpDims<kTargetHorizon, kTargetSubsteps, mpc::kLandingStateBounds, mpc::kLandingGeneralRows,
                 kTargetRateStates, kTargetRtiRefinement>;

// The mission's landing configuration with h = (N_mission h_mission) / N: same horizon length (or
// ROCKET_TARGET_HORIZON_S); the stage
// weights Q, R and the input-rate weights scale with h so that the summed stage cost approximates the same
// integral. The inputs without a previous-input state (the thrust, kTargetRateStates) have no rate weight; the
// height reference is kTargetHeightReference.
template <typename T>
mpc::OcpConfig<T> target_landing_config() {
  mpc::OcpConfig<T> c = mpc::landing_config<T>();
  const T mission_s = static_cast<T>(gen::LandingFormulationDims::horizon) * c.interval;  // [s]
  const T horizon_s = ROCKET_TARGET_HORIZON_S > 0 ? static_cast<T>(ROCKET_TARGET_HORIZON_S) : mission_s;
  const T h = horizon_s / static_cast<T>(kTargetHorizon);                                   // [s]
  const T scale = h / c.interval;
  c.interval = h;
  c.state_weight *= scale;
  c.input_weight *= scale;
  c.input_rate_weight *= scale;
  for (int i = 0; i < gen::ModelDims::nu - kTargetRateStates; ++i) c.input_rate_weight[i] = T(0);
  c.state_reference[gen::kY] = static_cast<T>(kTargetHeightReference);
  return c;
}

// SQP settings of the target formulation: the defaults with
// - a stronger re-centring of the QP warm start (slacks raised to >= 0.3, every complementarity product
//   to >= 10 x the cost-gradient scale, instead of 1e-2 and 100 x). With the defaults the real-time
//   iteration of this formulation runs into a period-2 pattern early in the descent (a tick that
//   converges, then one stopped at the QP iteration cap), and which tick hits the cap depends on the
//   last bits of the arithmetic: the same landing built with and without FMA contraction differed by
//   1.2 m in its trajectory, and the Cortex-M7 image by 2.4 m from the host build. With these floors the
//   two host builds agree to 3e-6 m (docs/targets.md, "Agreement"). The N = 100 host formulation keeps
//   the defaults: there, these floors made an envelope start crash.
// - the tick bounded for the Cortex-M7: the RTI QP stops after 10 IPM iterations (20 by default); the
//   tick's budget B (below) is the tighter cap in flight.
// - the far RTI warm start is that re-centring; the near one (the defaults) follows every RTI QP solved
//   within 7 iterations (any solved within the tick's budget B = 6). With the host's rule (near after at
//   most 6) the controller, once it had to start far, stayed far (measured at N = 30, B = 7: the reference
//   landing spent its last 5 s at the budget).
// The tick budget of the flight computer (docs/tick-contract.md): a Cortex-M7 at 480 MHz and ~1.5 cycles
// per instruction (double-precision FPv5 arithmetic is mostly single-issue) may spend kTickComputeShare of
// each period on the controller's computation; the rest of a period is the I/O's and the margin's. The
// computation is the rest of the tick (outside the IPM iterations: shift, linearization, filter,
// feedback) plus the IPM iterations, each measured on the emulated M7 (target_faults, target_landing).
inline constexpr double kCoreHz = 480.0e6;                    // [Hz]
inline constexpr double kCyclesPerInstruction = 1.5;
inline constexpr double kTickComputeShare = 0.625;            // 4 M of the 6.4 M instructions of a 20 ms tick
inline constexpr double kInstructionsOutsideQp = 1.2e6;       // per tick, the worst path: re-initialization,
                                                              // 1.0 M measured (target_faults, reset)
inline constexpr double kInstructionsPerIpmIteration = 0.42e6;  // 0.415 M measured (target_landing: median
                                                                // tick 1.58 M at 3, max 2.83 M at 6)

// IPM iterations a tick of period `tick` [s] may spend (at least 1).
constexpr int target_tick_qp_iterations(double tick) {
  const double instructions = kTickComputeShare * tick * kCoreHz / kCyclesPerInstruction;
  const double n = (instructions - kInstructionsOutsideQp) / kInstructionsPerIpmIteration;
  return n < 1.0 ? 1 : static_cast<int>(n);
}

// Controller settings of the flight images at control period `tick` [s]: the defaults with the navigation
// filter on (docs/estimation.md) and the tick's work budget of the flight computer.
template <typename T>
app::ControllerSettings<T> target_controller_settings(T tick) {
  app::ControllerSettings<T> s;
  s.tick = tick;
  s.estimator.enabled = true;
  s.tick_qp_iterations = target_tick_qp_iterations(static_cast<double>(tick));
  return s;
}

template <typename T>
mpc::SqpSettings<T> target_sqp_settings() {
  mpc::SqpSettings<T> s;
  s.qp.warm_start_floor = T(0.3);
  s.qp.warm_start_mu = T(10);
  s.rti_far_start_floor = s.qp.warm_start_floor;
  s.rti_far_start_mu = s.qp.warm_start_mu;
  s.rti_close_start_after = 7;  // the tick's budget B: any RTI QP solved within it
  s.rti_qp_max_iterations = 10;
  // No second-order corrections in the pre-flight solve: on this formulation they take it to another
  // minimum of the reference start (28 SQP iterations against 14, 125 M instructions against 73 M), whose
  // landing is 1.4 s longer with 587 budget-capped ticks against 237 (PIL, Cortex-M7).
  s.max_second_order_corrections = 0;
  return s;
}

}  // namespace rocket::targets
