// What every plant does with a command: clamp it to the truth's actuator limits (counted), and the engine that
// burns propellant ([plant] isp, dry_mass). One home for both, read by Rk4Plant and ChipmunkPlant.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "host_sim/plant/plant.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

// [m/s^2] standard gravity of the specific impulse (not the scenario's gravity), shared with the firmware's filter.
inline constexpr double kStandardGravity = model::kStandardGravity;

// Command [N, rad] clamped to [thrust_min, thrust_max] x [-nozzle_max, nozzle_max].
inline Vec2 clamp_to_limits(const VehicleConfig& v, const Vec2& command) {
  return Vec2(std::clamp(command(gen::kThrust), v.thrust_min, v.thrust_max),
              std::clamp(command(gen::kNozzle), -v.nozzle_max, v.nozzle_max));
}

// Counts one integrated command in stats; true when any component was outside the limits.
inline bool count_clamps(const VehicleConfig& v, const Vec2& command, ActuatorClampStats& stats) {
  const bool low = command(gen::kThrust) < v.thrust_min;
  const bool high = command(gen::kThrust) > v.thrust_max;
  const bool nozzle_limited = std::abs(command(gen::kNozzle)) > v.nozzle_max;
  const bool clamped = low || high || nozzle_limited;
  ++stats.commands;
  stats.clamped += clamped ? 1 : 0;
  stats.thrust_low += low ? 1 : 0;
  stats.thrust_high += high ? 1 : 0;
  stats.nozzle_limit += nozzle_limited ? 1 : 0;
  return clamped;
}

// The fuel-burn keys are consistent: none, or isp > 0 with 0 < dry_mass < mass.
inline bool valid_fuel_burn(const PlantConfig& p) {
  return p.isp == 0.0 ? p.dry_mass == 0.0
                      : p.isp > 0.0 && std::isfinite(p.isp) && p.dry_mass > 0.0 && p.dry_mass < p.mass;
}

// [N] thrust the engine gives for command thrust F at mass m [kg] (0 at or below the dry mass).
inline double engine_thrust(const PlantConfig& p, double F, double m) {
  return burns_fuel(p) && m <= p.dry_mass ? 0.0 : F;
}

// [kg/s] mass rate for engine thrust F [N] (0 without fuel burn).
inline double mass_rate(const PlantConfig& p, double F) {
  return burns_fuel(p) ? -F / (p.isp * kStandardGravity) : 0.0;
}

// [kg] propellant burnt down to mass m (empty without fuel burn).
inline std::optional<double> fuel_burnt(const PlantConfig& p, double m) {
  if (!burns_fuel(p)) return std::nullopt;
  return p.mass - m;
}

}  // namespace rocket::sim
