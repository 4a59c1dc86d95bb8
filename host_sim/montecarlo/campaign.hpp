// A Monte Carlo campaign (docs/cli.md, `rocketsim montecarlo`): a base scenario, the distribution of the
// initial states and the dispersions of vehicle, plant, actuators, wind and sensors. Read from a TOML
// campaign file or one of the built-in campaigns (nominal, stretch, dispersed).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "host_sim/common/types.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim::mc {

// A value drawn uniformly from [lo, hi]; lo == hi is a fixed value.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool dispersed() const { return hi > lo; }
};

// Initial states: uniform over a box, optionally preceded by the base scenario's initial state (run 0) and the
// 64 corners of the box (the next runs).
struct InitialDistribution {
  std::array<Range, kStateSize> state{};  // [x, y, alpha, vx, vy, alpha_rate] SI, world frame
  bool reference = true;                  // run 0 starts from the base scenario's initial.state
  bool corners = true;                    // then the 2^6 corners of the box
};

// Dispersions applied to every run (all default to none). Each is drawn once per run, in this order.
struct Dispersions {
  Range plant_mass_scale{1.0, 1.0};    // [-] plant.mass = scale * vehicle.mass
  Range plant_length_scale{1.0, 1.0};  // [-] plant.length = scale * vehicle.length
  Range thrust_scale{1.0, 1.0};        // [-] disturbance.thrust_scale
  Range thrust_bias{};                 // [N] disturbance.thrust_bias
  Range nozzle_bias{};                 // [rad] disturbance.nozzle_bias
  Range wind_x{};                      // [N] disturbance.wind_force[0], world frame
  Range wind_y{};                      // [N] disturbance.wind_force[1]
  Range torque{};                      // [N m] disturbance.torque
  Range gust_x{};                      // [N] disturbance.gust_force[0]
  Range gust_y{};                      // [N] disturbance.gust_force[1]
  Range gust_start{};                  // [s] disturbance.gust_start
  Range gust_duration{};               // [s] disturbance.gust_duration
  Range noise_scale{};                 // [-] disturbance.noise_std = scale * noise_std below
  Vec6 noise_std = Vec6::Zero();       // [SI] per state component, at noise_scale = 1
  Range delay_ticks{};                 // [ticks] integer, uniform over [lo, hi]
  // Drawn after the noise seed (so campaigns without them keep their streams); each defaults to the base
  // scenario's value.
  Range wind_speed_x{};        // [m/s] disturbance.wind_speed[0] (needs a drag area in the base)
  Range wind_speed_y{};        // [m/s] disturbance.wind_speed[1]
  Range turbulence_std{};      // [m/s] disturbance.turbulence_std
  Range sensor_delay_ticks{};  // [ticks] integer, disturbance.sensor_delay_ticks
  Range thrust_lag{};          // [s] disturbance.thrust_lag
  Range nozzle_lag{};          // [s] disturbance.nozzle_lag
  Range gust_speed_x{};        // [m/s] disturbance.gust_speed[0] (needs a drag area in the base)
  Range gust_speed_y{};        // [m/s] disturbance.gust_speed[1]
};

struct Campaign {
  std::string name;
  std::string description;
  std::string source;     // file path, or "built-in"
  std::int64_t runs = 0;  // default number of runs (--runs overrides)
  Scenario base;          // every run starts from this scenario
  InitialDistribution initial;
  Dispersions dispersion;
  std::string text;  // the campaign file's bytes (the fingerprint hashes them)
};

// Names of the built-in campaigns.
std::vector<std::string> builtin_campaign_names();

// A built-in campaign by name, or the campaign file at `name_or_path`. Throws ScenarioError (one line naming
// the file, line:column and key) for an unknown name, an unreadable file or a bad key or value.
Campaign load_campaign(const std::string& name_or_path);

// Parses and validates campaign TOML text; `source` names it in messages.
Campaign parse_campaign(std::string_view text, const std::string& source);

}  // namespace rocket::sim::mc
