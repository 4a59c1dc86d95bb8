#pragma once
// The landing formulation flown on the flight targets: the mission's landing OCP over the same 10 s
// horizon, on fewer, longer intervals (compile-time N, runtime interval), to fit a Cortex-M7 tick budget.
// Shared by the target images and by the host's native twin of the PIL run (host_sim/pil/).

#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"

#ifndef ROCKET_TARGET_HORIZON
#define ROCKET_TARGET_HORIZON 30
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

using TargetLandingDims =
    mpc::OcpDims<kTargetHorizon, kTargetSubsteps, mpc::kLandingStateBounds, mpc::kLandingGeneralRows>;

// The mission's landing configuration with h = (N_mission h_mission) / N: same horizon length (or
// ROCKET_TARGET_HORIZON_S); the stage
// weights Q, R scale with h so that the summed stage cost approximates the same integral.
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
  return c;
}

}  // namespace rocket::targets
