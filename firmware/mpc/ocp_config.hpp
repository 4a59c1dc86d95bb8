#pragma once
// Runtime description of one optimal-control formulation: interval, weights, references,
// constraints, vehicle. Sizes are compile-time (ocp_dims.hpp); everything here may change at run time.

#include <Eigen/Core>

#include "firmware/generated/mission_constants.hpp"
#include "firmware/model/model_types.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "firmware/mpc/formulation_fields.hpp"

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
  T glide_slope;                       // [-] soft rows |x - x_pad| <= glide_slope * y + glide_offset, if > 0
  T glide_offset;                      // [m]
  T lateral_speed_gain;                // [1/s] soft rows |vx| <= lateral_speed_gain * y + lateral_speed_min, if > 0
  T lateral_speed_min;                 // [m/s] (the lateral speed the plan may touch down with)
  T lateral_speed_onset;               // [s] the lateral-speed rows act at the nodes k >= 1 with k h >= onset
  T braking_gain;                      // [1/s] soft chord vy >= -(braking_gain * y + braking_min), if > 0 (set_descent_row)
  T braking_min;                       // [m/s]
  T braking_upper_gain;                // [1/s] the upper chord vy >= -(braking_upper_gain * y + braking_upper_min), if > 0
  T braking_upper_min;                 // [m/s]
  T braking_soft_l1;                   // L1 penalty on the braking row's slack (a preference: below soft_l1)
  T braking_soft_l2;                   // L2 penalty on the braking row's slack
  T soft_l1;                           // L1 weight on every constraint slack
  T soft_l2;                           // L2 weight on every constraint slack
  T thrust_floor;                      // [N] lower thrust bound of the plan (vehicle.thrust_min if larger)
  Input input_rate_weight;             // [1/(N/s)^2, 1/(rad/s)^2] stage cost w' ((u_k - u_{k-1}) / h)^2 on the
                                       // inputs with a previous-input state (mpc/ocp_model.hpp; others ignored)
  T fuel_weight;                       // [1/(N s)] stage cost fuel_weight h F_k (the thrust impulse)

  T pad_x() const { return state_reference[gen::kX]; }
  bool glide_slope_enabled() const { return glide_slope > T(0); }
  bool lateral_speed_enabled() const { return lateral_speed_gain > T(0); }
  bool braking_enabled() const { return braking_gain > T(0); }
  bool braking_upper_enabled() const { return braking_upper_gain > T(0); }
  T hover_thrust() const { return vehicle.mass * vehicle.gravity; }  // [N]
};

// What the plan's inputs are penalised around: zero (the seed paper) or hover thrust (landing).
enum class InputReference { Zero, Hover };

// The one mapping from a formulation to the OCP configuration. `Formulation` is the mission file's
// generated defaults (gen::FormulationDefaults) or a scenario's [formulation.*] (the host's
// FormulationConfig): the members of formulation_fields.hpp.
template <typename T, typename Formulation>
OcpConfig<T> make_ocp_config(const Formulation& f, const model::VehicleParams<T>& vehicle, T pad_x,
                             InputReference input_reference) {
  OcpConfig<T> c{};
  for_each_ocp_config_field(c, f, AssignFormulationField{});  // the members of the same name
  c.vehicle = vehicle;
  AssignFormulationField assign;
  assign(c.state_weight, f.Q);
  assign(c.input_weight, f.R);
  assign(c.terminal_state_weight, f.Qf);
  assign(c.terminal_input_weight, f.Rf);
  c.state_reference.setZero();
  c.state_reference[gen::kX] = pad_x;
  c.state_reference[gen::kY] = static_cast<T>(f.y_ref);
  c.input_reference.setZero();
  if (input_reference == InputReference::Hover) c.input_reference[gen::kThrust] = c.hover_thrust();
  return c;
}

// The soft-landing formulation of the mission file: inputs tracked around hover.
template <typename T>
OcpConfig<T> landing_config() {
  return make_ocp_config<T>(gen::kLandingFormulation, model::reference_vehicle<T>(),
                            static_cast<T>(gen::kTargetX), InputReference::Hover);
}

// The seed paper's formulation exactly: inputs penalised around zero, target [x_pad, 0, 0, 0, 0, 0].
template <typename T>
OcpConfig<T> paper_config() {
  return make_ocp_config<T>(gen::kPaperFormulation, model::reference_vehicle<T>(),
                            static_cast<T>(gen::kTargetX), InputReference::Zero);
}

}  // namespace rocket::mpc
