// The scenario's [disturbance] forces: constant wind force and torque plus a 1-cos gust, and the drag of the
// wind and of the body's own motion when drag areas are set (aerodynamics.hpp).
#pragma once

#include <optional>

#include "host_sim/plant/aerodynamics.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

class ScenarioDisturbance final : public DisturbanceSource {
 public:
  explicit ScenarioDisturbance(const DisturbanceConfig& config);
  // wind_force + torque + gust_force * 0.5 (1 - cos(2 pi (t - gust_start) / gust_duration)) during the gust,
  // plus the aerodynamic wrench.
  Wrench wrench(double t, const Vec6& s) const override;

 private:
  DisturbanceConfig config_;
  std::optional<Aerodynamics> aero_;
};

// True when the configuration applies any force or torque (aerodynamics included).
bool has_forces(const DisturbanceConfig& config);

}  // namespace rocket::sim
