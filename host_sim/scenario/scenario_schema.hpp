// The scenario schema, written once: every TOML key, the member it maps to and its allowed range.
// The TOML loader, validation, JSON export and equality all walk these visitors, so a key added here is
// parsed, checked, exported and compared everywhere.
//
// visit_fields(config, v) calls v(key, member, bounds) for each member of one section, where key is the
// key relative to the section, member is bool / double / int / std::int64_t / Vec2 / Vec6 (bounds apply
// element-wise; none for bool).
// visit_sections(scenario, f) calls f(section_path, section_config) in file order.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

#include "firmware/nav/estimator_settings.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

// Allowed closed/open interval for a number (integers are checked as doubles).
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  const char* text = nullptr;  // optional human form of the interval, e.g. "in (0, pi/2)"

  bool contains(double v) const;
  std::string describe() const;  // "> 0", ">= 0", "in (0, 0.002]", ...
};

Bounds any_value();          // any finite value
Bounds greater(double lo);   // (lo, inf)
Bounds at_least(double lo);  // [lo, inf)
Bounds interval(double lo, bool lo_open, double hi, bool hi_open, const char* text = nullptr);

inline constexpr double kMaxPlantStep = 0.002;  // [s] largest allowed plant RK4 step

template <class Self>
using if_vehicle = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, VehicleConfig>, int>;
template <class Self>
using if_plant = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, PlantConfig>, int>;
template <class Self>
using if_initial = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, InitialConfig>, int>;
template <class Self>
using if_target = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, TargetConfig>, int>;
template <class Self>
using if_touchdown = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, TouchdownConfig>, int>;
template <class Self>
using if_formulation = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, FormulationConfig>, int>;
template <class Self>
using if_simulation = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, SimulationConfig>, int>;
template <class Self>
using if_disturbance = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, DisturbanceConfig>, int>;
template <class Self>
using if_faults = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, FaultsConfig>, int>;
template <class Self>
using if_estimator = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, EstimatorConfig>, int>;
template <class Self>
using if_scenario = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, Scenario>, int>;

template <class Self, class V, if_vehicle<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("mass", c.mass, greater(0.0));
  v("length", c.length, greater(0.0));
  v("width", c.width, at_least(0.0));
  v("gravity", c.gravity, greater(0.0));
  v("thrust_min", c.thrust_min, at_least(0.0));
  v("thrust_max", c.thrust_max, greater(0.0));  // and > thrust_min (checked in validate)
  v("nozzle_max", c.nozzle_max, interval(0.0, true, 1.5707963267948966, true, "in (0, pi/2)"));
}

template <class Self, class V, if_plant<Self> = 0>
void visit_fields(Self& c, V&& v) {
  using Vehicle = std::conditional_t<std::is_const_v<Self>, const VehicleConfig, VehicleConfig>;
  visit_fields(static_cast<Vehicle&>(c), v);
  v("isp", c.isp, interval(0.0, false, 1.0e4, false));  // > 0 iff dry_mass > 0 (checked in validate)
  v("dry_mass", c.dry_mass, at_least(0.0));            // and < mass (checked in validate)
}

template <class Self, class V, if_initial<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("state", c.state, any_value());
}

template <class Self, class V, if_target<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("x", c.x, any_value());
}

template <class Self, class V, if_touchdown<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("x_err", c.x_err, greater(0.0));
  v("vx", c.vx, greater(0.0));
  v("vy", c.vy, greater(0.0));
  v("alpha", c.alpha, greater(0.0));
  v("alpha_rate", c.alpha_rate, greater(0.0));
  v("t_max", c.t_max, greater(0.0));
  v("upright_time", c.upright_time, interval(0.0, false, 1.0e3, false));
}

template <class Self, class V, if_formulation<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("horizon", c.horizon, at_least(1.0));  // and == compiled horizon (checked in validate)
  v("interval", c.interval, greater(0.0));
  v("substeps", c.substeps, at_least(1.0));  // and == compiled substeps (checked in validate)
  v("Q", c.Q, at_least(0.0));
  v("R", c.R, at_least(0.0));
  v("Qf", c.Qf, at_least(0.0));
  v("Rf", c.Rf, at_least(0.0));
  v("y_ref", c.y_ref, any_value());
  v("ground_floor_enabled", c.ground_floor_enabled, any_value());
  v("ground_floor", c.ground_floor, any_value());
  v("alpha_bound_enabled", c.alpha_bound_enabled, any_value());
  v("alpha_max", c.alpha_max, interval(0.0, false, 3.141592653589793, false, "in [0, pi]"));  // > 0 if enabled
  v("sink_rate_enabled", c.sink_rate_enabled, any_value());
  v("sink_rate_gain", c.sink_rate_gain, at_least(0.0));
  v("sink_rate_min", c.sink_rate_min, at_least(0.0));
  v("glide_slope", c.glide_slope, at_least(0.0));
  v("glide_offset", c.glide_offset, at_least(0.0));
  v("lateral_speed_gain", c.lateral_speed_gain, at_least(0.0));
  v("lateral_speed_min", c.lateral_speed_min, at_least(0.0));
  v("lateral_speed_onset", c.lateral_speed_onset, at_least(0.0));
  v("braking_gain", c.braking_gain, at_least(0.0));
  v("braking_min", c.braking_min, at_least(0.0));
  v("braking_upper_gain", c.braking_upper_gain, at_least(0.0));
  v("braking_upper_min", c.braking_upper_min, at_least(0.0));
  v("braking_soft_l1", c.braking_soft_l1, at_least(0.0));
  v("braking_soft_l2", c.braking_soft_l2, at_least(0.0));
  v("soft_l1", c.soft_l1, at_least(0.0));
  v("soft_l2", c.soft_l2, at_least(0.0));
  v("thrust_floor", c.thrust_floor, at_least(0.0));  // and < vehicle.thrust_max (checked in validate)
  v("input_rate_weight", c.input_rate_weight, at_least(0.0));  // and 0 without rate states (validate)
  v("fuel_weight", c.fuel_weight, at_least(0.0));
}

// A formulation's constraint value keys and the enable flag that giving them switches on.
struct EnablingKey {
  const char* value_key;
  const char* flag_key;
};
inline constexpr EnablingKey kEnablingKeys[] = {
    {"ground_floor", "ground_floor_enabled"},
    {"alpha_max", "alpha_bound_enabled"},
    {"sink_rate_gain", "sink_rate_enabled"},
    {"sink_rate_min", "sink_rate_enabled"},
};

template <class Self, class V, if_simulation<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("rate_hz", c.rate_hz, interval(0.0, true, 1.0e4, false));
  v("plant_step", c.plant_step, interval(0.0, true, kMaxPlantStep, false));
  v("t_max", c.t_max, interval(0.0, true, 1.0e5, false));
  v("max_distance", c.max_distance, greater(0.0));
  v("max_speed", c.max_speed, greater(0.0));
  v("max_alpha_rate", c.max_alpha_rate, greater(0.0));
}

template <class Self, class V, if_disturbance<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("wind_force", c.wind_force, any_value());
  v("torque", c.torque, any_value());
  v("gust_force", c.gust_force, any_value());
  v("gust_start", c.gust_start, at_least(0.0));
  v("gust_duration", c.gust_duration, at_least(0.0));
  v("noise_std", c.noise_std, at_least(0.0));
  v("seed", c.seed, at_least(0.0));
  v("thrust_scale", c.thrust_scale, greater(0.0));
  v("thrust_bias", c.thrust_bias, any_value());
  v("nozzle_bias", c.nozzle_bias, interval(-1.5707963267948966, true, 1.5707963267948966, true, "in (-pi/2, pi/2)"));
  v("delay_ticks", c.delay_ticks, interval(0.0, false, 1000.0, false));
  v("sensor_bias", c.sensor_bias, any_value());
  v("sensor_delay_ticks", c.sensor_delay_ticks, interval(0.0, false, 1000.0, false));
  v("thrust_lag", c.thrust_lag, interval(0.0, false, 10.0, false));
  v("nozzle_lag", c.nozzle_lag, interval(0.0, false, 10.0, false));
  v("nozzle_rate_max", c.nozzle_rate_max, at_least(0.0));
  v("wind_speed", c.wind_speed, any_value());
  v("gust_speed", c.gust_speed, any_value());
  v("turbulence_std", c.turbulence_std, at_least(0.0));
  v("turbulence_time", c.turbulence_time, interval(0.0, true, 1.0e3, false));
  v("drag_area_axial", c.drag_area_axial, at_least(0.0));
  v("drag_area_normal", c.drag_area_normal, at_least(0.0));
  v("cp_offset", c.cp_offset, any_value());
  v("air_density", c.air_density, interval(0.0, true, 100.0, false));
}

template <class Self, class V, if_estimator<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("enabled", c.enabled, any_value());
  v("measure_velocity", c.measure_velocity, any_value());
  v("delay_ticks", c.delay_ticks, interval(0.0, false, static_cast<double>(nav::kMaxSensorDelayTicks), false));
  v("measurement_std", c.measurement_std, greater(0.0));
  v("process_std", c.process_std, at_least(0.0));
  v("initial_std", c.initial_std, greater(0.0));
  v("estimate_disturbance", c.estimate_disturbance, any_value());
  v("disturbance_std", c.disturbance_std, at_least(0.0));
  v("disturbance_initial_std", c.disturbance_initial_std, at_least(0.0));
  v("disturbance_max", c.disturbance_max, at_least(0.0));
  v("estimate_mass", c.estimate_mass, any_value());
  v("mass_std", c.mass_std, at_least(0.0));
  v("mass_initial_std", c.mass_initial_std, at_least(0.0));
  v("mass_excitation", c.mass_excitation, at_least(0.0));
  v("mass_bound", c.mass_bound, interval(0.0, false, 1.0, true));
  v("isp", c.isp, interval(0.0, false, 1.0e4, false));
  v("command_uncertainty", c.command_uncertainty, interval(0.0, false, 10.0, false));
  v("gate_sigma", c.gate_sigma, greater(0.0));
}

// Windows: t_begin <= t_end (checked in validate).
template <class Self, class V, if_faults<Self> = 0>
void visit_fields(Self& c, V&& v) {
  v("measurement_nan", c.measurement_nan, at_least(0.0));
  v("measurement_inf", c.measurement_inf, at_least(0.0));
  v("component", c.component, interval(0.0, false, 5.0, false));
  v("measurement_frozen", c.measurement_frozen, at_least(0.0));
  v("measurement_missing", c.measurement_missing, at_least(0.0));
  v("measurement_outlier", c.measurement_outlier, at_least(0.0));
  v("outlier_offset", c.outlier_offset, any_value());
  v("qp_failure", c.qp_failure, at_least(0.0));
  v("qp_iteration_cap", c.qp_iteration_cap, at_least(0.0));
  v("qp_nonfinite", c.qp_nonfinite, at_least(0.0));
  v("overrun", c.overrun, at_least(0.0));
  v("overrun_delay", c.overrun_delay, interval(0.0, false, 10.0, false));
  v("clock_jump_time", c.clock_jump_time, at_least(0.0));
  v("clock_jump", c.clock_jump, interval(-1.0e3, false, 1.0e3, false));
}

// Sections in file order. The top-level `name` string is not a section (see scenario_loader.cpp).
template <class Self, class F, if_scenario<Self> = 0>
void visit_sections(Self& s, F&& f) {
  f("vehicle", s.vehicle);
  f("initial", s.initial);
  f("target", s.target);
  f("touchdown", s.touchdown);
  f("plant", s.plant);
  f("formulation.paper", s.formulation.paper);
  f("formulation.landing", s.formulation.landing);
  f("simulation", s.simulation);
  f("disturbance", s.disturbance);
  f("estimator", s.estimator);
  f("faults", s.faults);
}

}  // namespace rocket::sim
