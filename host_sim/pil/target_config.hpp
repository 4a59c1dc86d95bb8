// The Config and Initialize messages of the PIL link from a scenario (what the target controller is
// told), shared by the PIL controller and its native twin.
#pragma once

#include "firmware/app/controller_settings.hpp"
#include "firmware/comm/messages.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim::pil {

inline comm::ConfigMsg config_from_scenario(const Scenario& s) {
  comm::ConfigMsg m;
  m.tick = 1.0 / s.simulation.rate_hz;
  m.pad_x = s.target.x;
  m.mass = s.vehicle.mass;
  m.length = s.vehicle.length;
  m.width = s.vehicle.width;
  m.gravity = s.vehicle.gravity;
  m.thrust_min = s.vehicle.thrust_min;
  m.thrust_max = s.vehicle.thrust_max;
  m.nozzle_max = s.vehicle.nozzle_max;
  m.link_timeout_ms = 1000;
  return m;
}

// The pre-flight Initialize message: the scenario's initial state, the controller's default iteration cap.
inline comm::InitializeMsg initialize_from_scenario(const Scenario& s) {
  comm::InitializeMsg m;
  m.sqp_iterations = static_cast<std::uint32_t>(app::ControllerSettings<double>{}.init_sqp_iterations);
  for (std::size_t i = 0; i < 6; ++i) m.state[i] = s.initial.state[static_cast<Eigen::Index>(i)];
  return m;
}

}  // namespace rocket::sim::pil
