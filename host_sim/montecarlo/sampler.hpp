// The runs of a campaign: run i of seed S is a pure function of (campaign, S, i), whatever the threads or
// shards that compute it (docs/cli.md, `rocketsim montecarlo`).
#pragma once

#include <cstdint>
#include <string>

#include "host_sim/montecarlo/campaign.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim::mc {

// The drawn values of one run (the campaign's dispersions, resolved).
struct RunDispersion {
  double plant_mass = 0.0;     // [kg]
  double plant_length = 0.0;   // [m]
  double thrust_scale = 1.0;   // [-]
  double thrust_bias = 0.0;    // [N]
  double nozzle_bias = 0.0;    // [rad]
  double wind_x = 0.0;         // [N]
  double wind_y = 0.0;         // [N]
  double torque = 0.0;         // [N m]
  double gust_x = 0.0;         // [N]
  double gust_y = 0.0;         // [N]
  double gust_start = 0.0;     // [s]
  double gust_duration = 0.0;  // [s]
  double noise_scale = 0.0;    // [-]
  int delay_ticks = 0;         // [ticks]
  double wind_speed_x = 0.0;   // [m/s]
  double wind_speed_y = 0.0;   // [m/s]
  double turbulence_std = 0.0;  // [m/s]
  int sensor_delay_ticks = 0;  // [ticks]
  double thrust_lag = 0.0;     // [s]
  double nozzle_lag = 0.0;     // [s]
  double gust_speed_x = 0.0;   // [m/s]
  double gust_speed_y = 0.0;   // [m/s]
};

enum class StartKind : std::uint8_t { kReference, kCorner, kRandom };
const char* to_string(StartKind kind);

struct RunSpec {
  std::int64_t index = 0;
  StartKind start = StartKind::kRandom;
  RunDispersion dispersion;
  Scenario scenario;  // the base scenario with this run's initial state and dispersions
};

// Run `index` (>= 0) of the campaign with seed `seed`: run 0 the reference start (if the campaign has it), then
// the 64 box corners (if it has them), then uniform draws. Dispersions are drawn for every run, in a fixed order
// and count, from the run's own stream.
RunSpec sample_run(const Campaign& campaign, std::uint64_t seed, std::int64_t index);

// The base scenario with every dispersion at its lower (high = false) or upper end (validation of a campaign).
Scenario apply_dispersion_extreme(const Campaign& campaign, bool high);

}  // namespace rocket::sim::mc
