// Runtime vehicle description: model parameters and actuator limits, with the compiled-in
// defaults of the mission file (firmware/generated/mission_constants.hpp).
#pragma once

#include <cmath>
#include <cstdint>

#include "firmware/common/trig.hpp"
#include "firmware/generated/mission_constants.hpp"
#include "firmware/generated/rocket_dims.hpp"
#include "firmware/generated/rocket_dynamics.hpp"
#include "firmware/model/model_types.hpp"

namespace rocket::model {

// [m/s^2] standard gravity g0, the unit of the specific impulse (mdot = -F / (isp g0)).
inline constexpr double kStandardGravity = 9.80665;

template <typename T>
struct VehicleParams {
  T mass;        // [kg] the model's mass (the navigation filter may update it in flight)
  T length;      // [m] body length; nozzle at length/2 below the centre of mass
  T width;       // [m] base width; the two base corners are the ground-contact points
  T gravity;     // [m/s^2] downward (-y)
  T thrust_min;  // [N] lower thrust bound
  T thrust_max;  // [N] upper thrust bound
  T nozzle_max;  // [rad] symmetric nozzle bound |theta| <= nozzle_max
};

// The vehicle of the mission the firmware was generated from (codegen/missions/*.toml).
template <typename T>
constexpr VehicleParams<T> reference_vehicle() {
  return VehicleParams<T>{static_cast<T>(gen::kVehicle.mass),       static_cast<T>(gen::kVehicle.length),
                          static_cast<T>(gen::kVehicle.width),      static_cast<T>(gen::kVehicle.gravity),
                          static_cast<T>(gen::kVehicle.thrust_min), static_cast<T>(gen::kVehicle.thrust_max),
                          static_cast<T>(gen::kVehicle.nozzle_max)};
}

// p = [mass, length, gravity, d] in gen::ParamIndex order, the parameter vector of the model; d = 0 (nominal).
template <typename T>
ModelParams<T> model_parameters(const VehicleParams<T>& v) {
  ModelParams<T> p;
  p[gen::kMass] = v.mass;
  p[gen::kLength] = v.length;
  p[gen::kGravity] = v.gravity;
  p.template tail<kNd>().setZero();
  return p;
}

// p with the disturbance accelerations d [m/s^2, m/s^2, rad/s^2] (an estimate, or a known load).
template <typename T>
ModelParams<T> model_parameters(const VehicleParams<T>& v, const Disturbance<T>& d) {
  ModelParams<T> p = model_parameters(v);
  p.template tail<kNd>() = d;
  return p;
}

// [m] r: nozzle distance below the centre of mass (generated from the symbolic model).
template <typename T>
T nozzle_arm(const VehicleParams<T>& v) {
  const ModelParams<T> p = model_parameters(v);
  return gen::nozzle_arm(p.data());
}

// [kg m^2] I: moment of inertia about the centre of mass (generated from the symbolic model).
template <typename T>
T moment_of_inertia(const VehicleParams<T>& v) {
  const ModelParams<T> p = model_parameters(v);
  return gen::moment_of_inertia(p.data());
}

// [m] height of the lowest point of the body (the lower of the two base corners) above the pad:
//   h_low = y + (L/2) (1 - cos alpha) - (w/2) |sin alpha|.
// y is the centre-of-mass height relative to standing upright, so h_low = y when upright; ground
// contact when h_low <= 0. Valid for |alpha| <= pi/2 (base below the centre of mass).
template <typename T>
T lowest_point_height(const State<T>& s, const VehicleParams<T>& v) {
  using std::abs;
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  const T alpha = s[gen::kAlpha];
  return s[gen::kY] + T(0.5) * v.length * (T(1) - cos(alpha)) - T(0.5) * v.width * abs(sin(alpha));
}

enum class VehicleParamsStatus : std::uint8_t {
  kOk,
  kNonFinite,        // some field is NaN or infinite
  kBadMass,          // mass <= 0
  kBadLength,        // length <= 0
  kBadWidth,         // width < 0
  kBadGravity,       // gravity <= 0
  kBadThrustBounds,  // not 0 <= thrust_min < thrust_max
  kBadNozzleBound,   // not 0 < nozzle_max < pi/2
};

constexpr const char* to_string(VehicleParamsStatus status) {
  switch (status) {
    case VehicleParamsStatus::kOk:
      return "ok";
    case VehicleParamsStatus::kNonFinite:
      return "non_finite";
    case VehicleParamsStatus::kBadMass:
      return "bad_mass";
    case VehicleParamsStatus::kBadLength:
      return "bad_length";
    case VehicleParamsStatus::kBadWidth:
      return "bad_width";
    case VehicleParamsStatus::kBadGravity:
      return "bad_gravity";
    case VehicleParamsStatus::kBadThrustBounds:
      return "bad_thrust_bounds";
    case VehicleParamsStatus::kBadNozzleBound:
      return "bad_nozzle_bound";
  }
  return "unknown";
}

// Checks a runtime vehicle description (the same rules as the mission file schema).
template <typename T>
VehicleParamsStatus validate(const VehicleParams<T>& v) {
  using std::isfinite;
  const T fields[] = {v.mass, v.length, v.width, v.gravity, v.thrust_min, v.thrust_max, v.nozzle_max};
  for (const T value : fields) {
    if (!isfinite(value)) {
      return VehicleParamsStatus::kNonFinite;
    }
  }
  if (!(v.mass > T(0))) return VehicleParamsStatus::kBadMass;
  if (!(v.length > T(0))) return VehicleParamsStatus::kBadLength;
  if (!(v.width >= T(0))) return VehicleParamsStatus::kBadWidth;
  if (!(v.gravity > T(0))) return VehicleParamsStatus::kBadGravity;
  if (!(v.thrust_min >= T(0) && v.thrust_max > v.thrust_min)) {
    return VehicleParamsStatus::kBadThrustBounds;
  }
  if (!(v.nozzle_max > T(0) && v.nozzle_max < T(1.5707963267948966))) {
    return VehicleParamsStatus::kBadNozzleBound;
  }
  return VehicleParamsStatus::kOk;
}

}  // namespace rocket::model
