// The firmware's runtime OCP configuration from a scenario's [vehicle], [target] and [formulation.*].
#pragma once

#include "firmware/mpc/ocp_config.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

template <typename T>
mpc::OcpConfig<T> ocp_config_from_scenario(const Scenario& s, bool landing) {
  const FormulationConfig& f = landing ? s.formulation.landing : s.formulation.paper;
  mpc::OcpConfig<T> c{};
  c.interval = static_cast<T>(f.interval);
  const VehicleConfig& v = s.vehicle;
  c.vehicle = model::VehicleParams<T>{static_cast<T>(v.mass),       static_cast<T>(v.length),
                                      static_cast<T>(v.width),      static_cast<T>(v.gravity),
                                      static_cast<T>(v.thrust_min), static_cast<T>(v.thrust_max),
                                      static_cast<T>(v.nozzle_max)};
  c.state_weight = f.Q.cast<T>();
  c.input_weight = f.R.cast<T>();
  c.terminal_state_weight = f.Qf.cast<T>();
  c.terminal_input_weight = f.Rf.cast<T>();
  c.state_reference.setZero();
  c.state_reference[gen::kX] = static_cast<T>(s.target.x);
  c.state_reference[gen::kY] = static_cast<T>(f.y_ref);
  c.input_reference.setZero();
  if (landing) c.input_reference[gen::kThrust] = c.hover_thrust();
  c.ground_floor_enabled = f.ground_floor_enabled;
  c.ground_floor = static_cast<T>(f.ground_floor);
  c.alpha_bound_enabled = f.alpha_bound_enabled;
  c.alpha_max = static_cast<T>(f.alpha_max);
  c.sink_rate_enabled = f.sink_rate_enabled;
  c.sink_rate_gain = static_cast<T>(f.sink_rate_gain);
  c.sink_rate_min = static_cast<T>(f.sink_rate_min);
  c.glide_slope_enabled = glide_slope_enabled(f);
  c.glide_slope = static_cast<T>(f.glide_slope);
  c.glide_offset = static_cast<T>(f.glide_offset);
  c.soft_l1 = static_cast<T>(f.soft_l1);
  c.soft_l2 = static_cast<T>(f.soft_l2);
  c.thrust_floor = static_cast<T>(f.thrust_floor);
  return c;
}

}  // namespace rocket::sim
