#pragma once
// Runtime description of one optimal-control formulation: interval, weights, references,
// constraints, vehicle. Sizes are compile-time (ocp_dims.hpp); everything here may change at run time.

#include <cstddef>

#include <Eigen/Core>

#include "firmware/generated/mission_constants.hpp"
#include "firmware/model/model_types.hpp"
#include "firmware/model/vehicle_params.hpp"

namespace rocket::mpc {

template <typename T>
struct OcpConfig {
  using State = model::State<T>;
  using Input = model::Input<T>;

  T interval;                          // [s] h, length of one shooting interval
  model::VehicleParams<T> vehicle;     // the controller's model of the vehicle

  State state_weight;                  // diag(Q), stage state weights
  Input input_weight;                  // diag(R), stage input weights
  State terminal_state_weight;         // diag(Qf)
  Input terminal_input_weight;         // diag(Rf) on the terminal input u_N (docs/design.md: the paper formulation)
  State state_reference;               // [m, m, rad, m/s, m/s, rad/s] tracked state (pad x, y_ref, 0...)
  Input input_reference;               // [N, rad] tracked input (landing: hover thrust; paper: 0)

  bool ground_floor_enabled;           // soft bound y >= ground_floor
  T ground_floor;                      // [m]
  bool alpha_bound_enabled;            // soft bound |alpha| <= alpha_max
  T alpha_max;                         // [rad]
  bool sink_rate_enabled;              // soft row vy >= -(sink_rate_gain * y + sink_rate_min)
  T sink_rate_gain;                    // [1/s]
  T sink_rate_min;                     // [m/s]
  bool glide_slope_enabled;            // soft rows |x - x_pad| <= glide_slope * y + glide_offset
  T glide_slope;                       // [-]
  T glide_offset;                      // [m]
  T soft_l1;                           // L1 weight on every constraint slack
  T soft_l2;                           // L2 weight on every constraint slack
  T thrust_floor;                      // [N] lower thrust bound of the plan (vehicle.thrust_min if larger)

  T pad_x() const { return state_reference[gen::kX]; }
  T hover_thrust() const { return vehicle.mass * vehicle.gravity; }  // [N]
};

namespace detail {

template <typename T, std::size_t R>
Eigen::Matrix<T, static_cast<int>(R), 1> from_array(const double (&values)[R]) {
  Eigen::Matrix<T, static_cast<int>(R), 1> v;
  for (std::size_t i = 0; i < R; ++i) v[static_cast<Eigen::Index>(i)] = static_cast<T>(values[i]);
  return v;
}

template <typename T>
OcpConfig<T> from_defaults(const gen::FormulationDefaults& f) {
  OcpConfig<T> c{};
  c.interval = static_cast<T>(f.interval);
  c.vehicle = model::reference_vehicle<T>();
  c.state_weight = from_array<T>(f.Q);
  c.input_weight = from_array<T>(f.R);
  c.terminal_state_weight = from_array<T>(f.Qf);
  c.terminal_input_weight = from_array<T>(f.Rf);
  c.state_reference.setZero();
  c.state_reference[gen::kX] = static_cast<T>(gen::kTargetX);
  c.state_reference[gen::kY] = static_cast<T>(f.y_ref);
  c.input_reference.setZero();
  c.ground_floor_enabled = f.ground_floor_enabled;
  c.ground_floor = static_cast<T>(f.ground_floor);
  c.alpha_bound_enabled = f.alpha_bound_enabled;
  c.alpha_max = static_cast<T>(f.alpha_max);
  c.sink_rate_enabled = f.sink_rate_enabled;
  c.sink_rate_gain = static_cast<T>(f.sink_rate_gain);
  c.sink_rate_min = static_cast<T>(f.sink_rate_min);
  c.glide_slope_enabled = f.glide_slope_enabled;
  c.glide_slope = static_cast<T>(f.glide_slope);
  c.glide_offset = static_cast<T>(f.glide_offset);
  c.soft_l1 = static_cast<T>(f.soft_l1);
  c.soft_l2 = static_cast<T>(f.soft_l2);
  c.thrust_floor = static_cast<T>(f.thrust_floor);
  return c;
}

}  // namespace detail

// The soft-landing formulation of the mission file: inputs tracked around hover.
template <typename T>
OcpConfig<T> landing_config() {
  OcpConfig<T> c = detail::from_defaults<T>(gen::kLandingFormulation);
  c.input_reference[gen::kThrust] = c.hover_thrust();
  return c;
}

// The seed paper's formulation exactly: inputs penalised around zero, target [x_pad, 0, 0, 0, 0, 0].
template <typename T>
OcpConfig<T> paper_config() {
  return detail::from_defaults<T>(gen::kPaperFormulation);
}

}  // namespace rocket::mpc
