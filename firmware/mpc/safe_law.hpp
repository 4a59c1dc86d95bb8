#pragma once
// A simple stabilizing law: attitude hold (or a small lateral correction) with thrust that tracks a
// vertical-velocity command. Pure math, no solver. Used for the controller's last-resort fallback and
// to roll out a dynamically consistent cold-start guess for the SQP.

#include <cmath>

#include "firmware/common/trig.hpp"
#include "firmware/generated/rocket_dims.hpp"
#include "firmware/model/model_types.hpp"
#include "firmware/model/vehicle_params.hpp"

namespace rocket::mpc {

template <typename T>
struct SafeLawGains {
  T attitude_frequency = T(1.5);   // [rad/s] closed-loop natural frequency of the attitude loop
  T attitude_damping = T(0.9);     // [-]
  T vertical_gain = T(1.0);        // [1/s] thrust correction per m/s of vertical-velocity error
  T lateral_gain = T(0.0);         // [rad/m] attitude command per m of lateral error (0: attitude hold)
  T lateral_rate_gain = T(0.0);    // [rad s/m] attitude command per m/s of lateral velocity
  T max_attitude_command = T(0.3); // [rad]
  T descent_gain = T(0.0);         // [1/s] vy command = -(descent_gain * y + descent_min) (0, 0: hover)
  T descent_min = T(0.0);          // [m/s]
  T max_descent_rate = T(20.0);    // [m/s]
};

template <typename T>
T clamp_to(T v, T lo, T hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

// u [N, rad] clamped to the vehicle's actuator box.
template <typename T>
void clamp_to_actuators(model::Input<T>& u, const model::VehicleParams<T>& v) {
  u[gen::kThrust] = clamp_to(u[gen::kThrust], v.thrust_min, v.thrust_max);
  u[gen::kNozzle] = clamp_to(u[gen::kNozzle], -v.nozzle_max, v.nozzle_max);
}

// Command [N, rad] for state s; always finite and inside the vehicle's input bounds for a finite s.
template <typename T>
model::Input<T> safe_law(const model::State<T>& s, const model::VehicleParams<T>& v, T pad_x,
                         const SafeLawGains<T>& g) {
  using ::rocket::math::cos;
  const T alpha_cmd = clamp_to(g.lateral_gain * (pad_x - s[gen::kX]) - g.lateral_rate_gain * s[gen::kVx],
                               -g.max_attitude_command, g.max_attitude_command);
  const T vy_cmd = -clamp_to(g.descent_gain * s[gen::kY] + g.descent_min, T(0), g.max_descent_rate);
  const T cos_alpha = clamp_to(cos(s[gen::kAlpha]), T(0.3), T(1));
  const T accel = v.gravity + g.vertical_gain * (vy_cmd - s[gen::kVy]);  // [m/s^2] wanted along y
  model::Input<T> u;
  u[gen::kThrust] = clamp_to(v.mass * accel / cos_alpha, v.thrust_min, v.thrust_max);
  // alpha'' = -(r F / I) sin(theta): choose theta for alpha'' = -w^2 (alpha - cmd) - 2 z w alpha'.
  const T thrust = u[gen::kThrust] > T(1e-3) * v.thrust_max ? u[gen::kThrust] : T(1e-3) * v.thrust_max;
  const T authority = model::nozzle_arm(v) * thrust / model::moment_of_inertia(v);  // [1/s^2] per rad
  const T w = g.attitude_frequency;
  const T wanted = w * w * (s[gen::kAlpha] - alpha_cmd) + T(2) * g.attitude_damping * w * s[gen::kAlphaRate];
  u[gen::kNozzle] = clamp_to(wanted / authority, -v.nozzle_max, v.nozzle_max);
  if (!(u[gen::kThrust] == u[gen::kThrust]) || !(u[gen::kNozzle] == u[gen::kNozzle])) {
    u[gen::kThrust] = clamp_to(v.mass * v.gravity, v.thrust_min, v.thrust_max);  // NaN state: hover
    u[gen::kNozzle] = T(0);
  }
  return u;
}

}  // namespace rocket::mpc
