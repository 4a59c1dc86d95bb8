// A landing scenario: vehicle (controller model), plant (simulated truth), initial state, pad, touchdown
// tolerances, MPC formulations, simulation settings and disturbances. Mirrors the TOML scenario file
// (docs/cli.md): every member path equals its TOML key path (e.g. `vehicle.mass`, `formulation.paper.Q`).
#pragma once

#include <cstdint>
#include <string>

#include "firmware/model/vehicle_params.hpp"
#include "host_sim/common/types.hpp"

namespace rocket::sim {

// Vehicle description {mass, length, width, gravity, thrust_min, thrust_max, nozzle_max} [kg, m, m, m/s^2,
// N, N, rad]: used both for what the controller assumes ([vehicle]) and for the truth ([plant]).
using VehicleConfig = model::VehicleParams<double>;

// The simulated truth ([plant]): a vehicle that may also burn propellant, mdot = -F / (isp * g0), its inertia
// following its mass (I = m L^2 / 12). mass is the mass at t = 0 (wet).
struct PlantConfig : VehicleConfig {
  double isp = 0.0;       // [s] specific impulse; 0 (no key): the plant burns no propellant
  double dry_mass = 0.0;  // [kg] given with isp: 0 < dry_mass < mass; at dry_mass the engine gives no thrust
};

// The plant burns propellant iff isp > 0.
inline bool burns_fuel(const PlantConfig& p) { return p.isp > 0.0; }

struct InitialConfig {
  Vec6 state = Vec6::Zero();  // [x, y, alpha, vx, vy, alpha_rate] SI, world frame
};

struct TargetConfig {
  double x = 0.0;  // [m] pad position; the target state is [x, 0, 0, 0, 0, 0]
};

// Tolerances that make a touchdown "landed" (absolute values at first ground contact).
struct TouchdownConfig {
  double x_err = 0.0;       // [m]     |x - target.x|
  double vx = 0.0;          // [m/s]
  double vy = 0.0;          // [m/s]
  double alpha = 0.0;       // [rad]
  double alpha_rate = 0.0;  // [rad/s]
  double t_max = 0.0;       // [s]     touchdown must happen by then
  double upright_time = 2.0;  // [s]   the body must stay upright this long after contact (plants that simulate it)
};

// One MPC formulation (weights are diagonals). horizon and substeps are compile-time sizes of the firmware.
// Soft constraints have an enable flag; in a scenario file, giving a constraint's value key enables it
// unless its *_enabled key is given too. The glide-slope cone is enabled iff glide_slope > 0,
// the lateral-speed limit iff lateral_speed_gain > 0.
struct FormulationConfig {
  int horizon = 0;                    // N shooting intervals (compile-time)
  double interval = 0.0;              // [s] h, length of one shooting interval
  int substeps = 0;                   // RK4 substeps per interval (compile-time)
  Vec6 Q = Vec6::Zero();              // stage state weights
  Vec2 R = Vec2::Zero();              // stage input weights
  Vec6 Qf = Vec6::Zero();             // terminal state weights
  Vec2 Rf = Vec2::Zero();             // terminal input weights
  double y_ref = 0.0;                 // [m] height reference
  bool ground_floor_enabled = false;  // soft bound y >= ground_floor at every shooting node
  double ground_floor = 0.0;          // [m]
  bool alpha_bound_enabled = false;   // soft bound |alpha| <= alpha_max
  double alpha_max = 0.0;             // [rad]
  bool sink_rate_enabled = false;     // soft limit vy >= -(sink_rate_gain * y + sink_rate_min)
  double sink_rate_gain = 0.0;        // [1/s]
  double sink_rate_min = 0.0;         // [m/s]
  double glide_slope = 0.0;           // [-] soft cone (active if > 0) |x - x_pad| <= glide_slope * y + glide_offset
  double glide_offset = 0.0;          // [m]
  double lateral_speed_gain = 0.0;    // [1/s] soft limit (active if > 0) |vx| <= lateral_speed_gain * y + lateral_speed_min
  double lateral_speed_min = 0.0;     // [m/s]
  double lateral_speed_onset = 0.0;   // [s] the rows act at the nodes k >= 1 with k h >= onset
  double braking_gain = 0.0;          // [1/s] soft row (active if > 0) vy >= -(braking_gain * y + braking_min)
  double braking_min = 0.0;           // [m/s]
  double braking_upper_gain = 0.0;    // [1/s] soft row (active if > 0) vy >= -(braking_upper_gain * y + braking_upper_min)
  double braking_upper_min = 0.0;     // [m/s]
  double braking_soft_l1 = 0.0;       // L1 penalty on the braking row's slack
  double braking_soft_l2 = 0.0;       // L2 penalty on the braking row's slack
  double soft_l1 = 0.0;               // L1 penalty on constraint slacks
  double soft_l2 = 0.0;               // L2 penalty on constraint slacks
  double thrust_floor = 0.0;          // [N] lower thrust bound of the plan (vehicle thrust_min if larger)
  Vec2 input_rate_weight = Vec2::Zero();  // [1/(N/s)^2, 1/(rad/s)^2] weights of |(u_k - u_{k-1}) / h|^2
  double fuel_weight = 0.0;           // [1/(N s)] weight of the thrust impulse h F_k
};

struct FormulationsConfig {
  FormulationConfig paper;    // the seed paper's formulation
  FormulationConfig landing;  // the soft-landing formulation (default controller)
};

// Closed-loop simulation settings (host only).
struct SimulationConfig {
  double rate_hz = 50.0;          // [Hz] control rate (one controller call per tick)
  double plant_step = 0.001;      // [s]  largest plant RK4 step, <= 0.002
  double t_max = 0.0;             // [s]  simulated time limit; defaults to touchdown.t_max
  double max_distance = 1.0e4;    // [m]  diverged when |x - target.x| or |y| exceeds it
  double max_speed = 1.0e3;       // [m/s] diverged when |vx| or |vy| exceeds it
  double max_alpha_rate = 100.0;  // [rad/s] diverged when |alpha_rate| exceeds it
};

// Disturbances and sensor/actuator errors applied by the simulator (host only). All default to none.
struct DisturbanceConfig {
  Vec2 wind_force = Vec2::Zero();  // [N] constant force on the centre of mass, world frame (x, y)
  double torque = 0.0;             // [N m] constant torque, positive clockwise (same sense as alpha)
  Vec2 gust_force = Vec2::Zero();  // [N] peak of a 1-cos gust force, world frame (x, y)
  double gust_start = 0.0;         // [s] gust onset
  double gust_duration = 0.0;      // [s] gust length (0 disables the gust)
  Vec6 noise_std = Vec6::Zero();   // measurement noise standard deviation per state component (SI)
  std::int64_t seed = 1;           // seed of the measurement-noise generator
  double thrust_scale = 1.0;       // [-] actual thrust = thrust_scale * F + thrust_bias
  double thrust_bias = 0.0;        // [N]
  double nozzle_bias = 0.0;        // [rad] actual nozzle angle = theta + nozzle_bias
  int delay_ticks = 0;             // commands reach the actuators this many control ticks late
  Vec6 sensor_bias = Vec6::Zero();  // constant measurement error per state component (SI), after the noise
  int sensor_delay_ticks = 0;       // the controller receives the measurement taken this many ticks earlier
  double thrust_lag = 0.0;          // [s] first-order time constant of the thrust actuator (0: none)
  double nozzle_lag = 0.0;          // [s] first-order time constant of the nozzle actuator (0: none)
  double nozzle_rate_max = 0.0;     // [rad/s] nozzle slew-rate limit (0: none)
  // Wind and drag (host_sim/plant/aerodynamics.hpp): none unless a drag area is set.
  Vec2 wind_speed = Vec2::Zero();  // [m/s] steady air velocity, world frame
  Vec2 gust_speed = Vec2::Zero();  // [m/s] peak of a 1-cos gust of air velocity (gust_start, gust_duration)
  double turbulence_std = 0.0;     // [m/s] standard deviation of the turbulence per axis (0: none)
  double turbulence_time = 1.0;    // [s] its correlation time
  double drag_area_axial = 0.0;    // [m^2] C_D * area along the body axis
  double drag_area_normal = 0.0;   // [m^2] C_D * area across the body axis
  double cp_offset = 0.0;          // [m] centre of pressure from the centre of mass along the axis (+: nose)
  double air_density = 1.225;      // [kg/m^3]
};

// Injected faults (host only; docs/faults.md). A window [t_begin, t_end) [s] holds the controller ticks at
// t_begin <= t < t_end; [0, 0] (the default) holds none. Solver and clock faults act on the firmware
// controllers only (through their fault hook and their injected clock).
struct FaultsConfig {
  Vec2 measurement_nan = Vec2::Zero();      // measurement[component] is NaN
  Vec2 measurement_inf = Vec2::Zero();      // measurement[component] is +Inf
  int component = 1;                        // state component (0..5) of the NaN and Inf faults
  Vec2 measurement_frozen = Vec2::Zero();   // the measurement of the window's first tick, repeated bit for bit
  Vec2 measurement_missing = Vec2::Zero();  // no measurement reaches the controller
  Vec2 measurement_outlier = Vec2::Zero();  // outlier_offset added to the measurement
  Vec6 outlier_offset = Vec6::Zero();       // SI, per state component
  Vec2 qp_failure = Vec2::Zero();           // every QP solve fails (QpFault::Failure)
  Vec2 qp_iteration_cap = Vec2::Zero();     // every QP solve runs to its iteration cap
  Vec2 qp_nonfinite = Vec2::Zero();         // a NaN enters every QP's data
  Vec2 overrun = Vec2::Zero();              // the controller's clock advances overrun_delay inside each tick
  double overrun_delay = 0.0;               // [s]
  double clock_jump_time = 0.0;             // [s] the first tick at or after it sees its clock jump...
  double clock_jump = 0.0;                  // [s] ...by this much, once (signed; 0: no jump)
};

// The flight controller's navigation filter ([estimator]; firmware/nav/estimator_settings.hpp holds the meaning
// and the defaults of every field, docs/estimation.md the method). Host mirror with TOML-friendly types.
struct EstimatorConfig {
  bool enabled;
  bool measure_velocity;          // true: full-state measurement; false: [x, y, alpha] only
  int delay_ticks;                // sensor delay the filter compensates [ticks]
  Vec6 measurement_std;           // SI per state component
  Vec6 process_std;               // [unit / sqrt(s)]
  Vec6 initial_std;               // SI
  bool estimate_disturbance;
  Vec3 disturbance_std;           // [m/s^2, m/s^2, rad/s^2 per sqrt(s)]
  Vec3 disturbance_initial_std;   // [m/s^2, m/s^2, rad/s^2]
  Vec3 disturbance_max;           // [m/s^2, m/s^2, rad/s^2]
  bool estimate_mass;
  double mass_std;                // [kg / sqrt(s)]
  double mass_initial_std;        // [kg]
  double mass_excitation;         // [N]
  double mass_bound;              // [-]
  double isp;                     // [s] 0: the filter assumes a constant mass
  double command_uncertainty;     // [-] fraction of the command's last change
  double gate_sigma;              // [-]
};

// The firmware's defaults (nav::EstimatorSettings), the filter on.
EstimatorConfig default_estimator();

struct Scenario {
  std::string name = "reference";
  VehicleConfig vehicle{};  // what the controller's model assumes
  InitialConfig initial;
  TargetConfig target;
  TouchdownConfig touchdown;
  PlantConfig plant{};    // the simulated truth; its vehicle keys default to [vehicle]
  FormulationsConfig formulation;
  SimulationConfig simulation;
  DisturbanceConfig disturbance;
  EstimatorConfig estimator = default_estimator();
  FaultsConfig faults;
};

// The built-in reference scenario, built from the generated mission defaults.
Scenario reference_scenario();

// Checks every value (finite, in range, compile-time sizes). Throws ScenarioError naming the full key.
void validate(const Scenario& s);

// Field-by-field exact equality (all members, doubles compared with ==).
bool operator==(const Scenario& a, const Scenario& b);
bool operator!=(const Scenario& a, const Scenario& b);

// Target state [target.x, 0, 0, 0, 0, 0].
Vec6 target_state(const Scenario& s);

}  // namespace rocket::sim
