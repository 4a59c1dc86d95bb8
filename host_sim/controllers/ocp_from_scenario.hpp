// The firmware's runtime OCP configuration from a scenario's [vehicle], [target] and [formulation.*].
#pragma once

#include "firmware/mpc/ocp_config.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

template <typename T>
mpc::OcpConfig<T> ocp_config_from_scenario(const Scenario& s, bool landing) {
  const VehicleConfig& v = s.vehicle;
  const model::VehicleParams<T> vehicle{static_cast<T>(v.mass),       static_cast<T>(v.length),
                                        static_cast<T>(v.width),      static_cast<T>(v.gravity),
                                        static_cast<T>(v.thrust_min), static_cast<T>(v.thrust_max),
                                        static_cast<T>(v.nozzle_max)};
  return mpc::make_ocp_config<T>(landing ? s.formulation.landing : s.formulation.paper, vehicle,
                                 static_cast<T>(s.target.x),
                                 landing ? mpc::InputReference::Hover : mpc::InputReference::Zero);
}

}  // namespace rocket::sim
