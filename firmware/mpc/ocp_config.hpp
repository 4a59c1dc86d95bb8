#pragma once
// Runtime description of one optimal-control formulation: interval, weights, references,
// constraints, vehicle. Sizes are compile-time (ocp_dims.hpp); everything here may change at run time.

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
  T glide_slope;                       // [-] soft rows |x - x_pad| <= glide_slope * y + glide_offset, if > 0
  T glide_offset;                      // [m]
  T lateral_speed_gain;                // [1/s] soft rows |vx| <= lateral_speed_gain * y + lateral_speed_min, if > 0
  T lateral_speed_min;                 // [m/s] (the lateral speed the plan may touch down with)
  T soft_l1;                           // L1 weight on every constraint slack
  T soft_l2;                           // L2 weight on every constraint slack
  T thrust_floor;                      // [N] lower thrust bound of the plan (vehicle.thrust_min if larger)
  Input input_rate_weight;             // [1/(N/s)^2, 1/(rad/s)^2] stage cost w' ((u_k - u_{k-1}) / h)^2 on the
                                       // inputs with a previous-input state (mpc/ocp_model.hpp; others ignored)
  T fuel_weight;                       // [1/(N s)] stage cost fuel_weight h F_k (the thrust impulse)

  T pad_x() const { return state_reference[gen::kX]; }
  bool glide_slope_enabled() const { return glide_slope > T(0); }
  bool lateral_speed_enabled() const { return lateral_speed_gain > T(0); }
  T hover_thrust() const { return vehicle.mass * vehicle.gravity; }  // [N]
};

// What the plan's inputs are penalised around: zero (the seed paper) or hover thrust (landing).
enum class InputReference { Zero, Hover };

// The one mapping from a formulation to the OCP configuration. `Formulation` is the mission file's
// generated defaults (gen::FormulationDefaults) or a scenario's [formulation.*] (the host's
// FormulationConfig): the same field names, weight vectors indexable with [].
template <typename T, typename Formulation>
OcpConfig<T> make_ocp_config(const Formulation& f, const model::VehicleParams<T>& vehicle, T pad_x,
                             InputReference input_reference) {
  OcpConfig<T> c{};
  c.interval = static_cast<T>(f.interval);
  c.vehicle = vehicle;
  for (int i = 0; i < model::kNx; ++i) {
    c.state_weight[i] = static_cast<T>(f.Q[i]);
    c.terminal_state_weight[i] = static_cast<T>(f.Qf[i]);
  }
  for (int i = 0; i < model::kNu; ++i) {
    c.input_weight[i] = static_cast<T>(f.R[i]);
    c.terminal_input_weight[i] = static_cast<T>(f.Rf[i]);
    c.input_rate_weight[i] = static_cast<T>(f.input_rate_weight[i]);
  }
  c.state_reference.setZero();
  c.state_reference[gen::kX] = pad_x;
  c.state_reference[gen::kY] = static_cast<T>(f.y_ref);
  c.input_reference.setZero();
  if (input_reference == InputReference::Hover) c.input_reference[gen::kThrust] = c.hover_thrust();
  c.ground_floor_enabled = f.ground_floor_enabled;
  c.ground_floor = static_cast<T>(f.ground_floor);
  c.alpha_bound_enabled = f.alpha_bound_enabled;
  c.alpha_max = static_cast<T>(f.alpha_max);
  c.sink_rate_enabled = f.sink_rate_enabled;
  c.sink_rate_gain = static_cast<T>(f.sink_rate_gain);
  c.sink_rate_min = static_cast<T>(f.sink_rate_min);
  c.glide_slope = static_cast<T>(f.glide_slope);
  c.glide_offset = static_cast<T>(f.glide_offset);
  c.lateral_speed_gain = static_cast<T>(f.lateral_speed_gain);
  c.lateral_speed_min = static_cast<T>(f.lateral_speed_min);
  c.soft_l1 = static_cast<T>(f.soft_l1);
  c.soft_l2 = static_cast<T>(f.soft_l2);
  c.thrust_floor = static_cast<T>(f.thrust_floor);
  c.fuel_weight = static_cast<T>(f.fuel_weight);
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
