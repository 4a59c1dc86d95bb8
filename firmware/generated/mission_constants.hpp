// mission_constants.hpp: constexpr defaults of every mission key (SI units, radians)
// Generated from codegen/missions/reference.toml by codegen/generate.py. DO NOT EDIT.
// To change it, edit the mission file or codegen/*.py and run
// `cmake --build <build> --target regenerate` (docs/adding-a-vehicle.md).
// inputs-sha256: e918b211f3ca1c5254eaece28bae22c08cd2b6089fe16fe8c088d6e4ca264e7b
// (SHA-256 over the mission file bytes and the generator sources codegen/*.py)
#pragma once

namespace rocket::gen {

// What the controller's model assumes (runtime parameters; these are the defaults).
struct VehicleDefaults {
  double mass;        // [kg]
  double length;      // [m] nozzle at length/2 below the centre of mass
  double width;       // [m] base width (the base corners are the contact points)
  double gravity;     // [m/s^2]
  double thrust_min;  // [N]
  double thrust_max;  // [N]
  double nozzle_max;  // [rad] symmetric nozzle deflection limit
};

// Touchdown tolerances that make an outcome 'landed'.
struct TouchdownDefaults {
  double x_err;       // [m] |x - target x|
  double vx;          // [m/s] |vx|
  double vy;          // [m/s] |vy|
  double alpha;       // [rad] |alpha|
  double alpha_rate;  // [rad/s] |alpha_rate|
  double t_max;       // [s] touchdown must happen by then
};

// The simulated truth (defaults equal the vehicle).
struct PlantDefaults {
  double mass;    // [kg]
  double length;  // [m]
};

// Runtime defaults of one MPC formulation (the sizes are in rocket_dims.hpp).
// An absent optional key means: constraint disabled, y_ref = 0, soft weights 1e3.
struct FormulationDefaults {
  double interval;  // [s] h, length of one shooting interval
  double Q[6];      // stage state weights (diagonal)
  double R[2];      // stage input weights (diagonal)
  double Qf[6];     // terminal state weights (diagonal)
  double Rf[2];     // terminal input weights (diagonal)
  double y_ref;     // [m] height reference
  bool ground_floor_enabled;
  double ground_floor;  // [m] soft bound y >= ground_floor
  bool alpha_bound_enabled;
  double alpha_max;  // [rad] soft bound |alpha| <= alpha_max
  bool sink_rate_enabled;
  double sink_rate_gain;        // [1/s] soft bound vy >= -(sink_rate_gain * y + sink_rate_min)
  double sink_rate_min;         // [m/s]
  double glide_slope;           // [-] soft cone |x - x_pad| <= glide_slope * y + glide_offset, if > 0
  double glide_offset;          // [m]
  double lateral_speed_gain;    // [1/s] soft rows |vx| <= lateral_speed_gain * y + lateral_speed_min, if > 0
  double lateral_speed_min;     // [m/s]
  double lateral_speed_onset;   // [s] the lateral-speed rows act at the nodes with k h >= onset (and k >= 1)
  double braking_gain;          // [1/s] soft row vy >= -(braking_gain * y + braking_min), if > 0
  double braking_min;           // [m/s]
  double braking_upper_gain;    // [1/s] soft row vy >= -(braking_upper_gain * y + braking_upper_min), if > 0
  double braking_upper_min;     // [m/s]
  double braking_soft_l1;       // L1 penalty on the braking row's slack
  double braking_soft_l2;       // L2 penalty on the braking row's slack
  double soft_l1;               // L1 penalty on constraint slacks
  double soft_l2;               // L2 penalty on constraint slacks
  double thrust_floor;          // [N] lower thrust bound of the plan (the vehicle's thrust_min if larger)
  double input_rate_weight[2];  // [1/(N/s)^2, 1/(rad/s)^2] weights of |(u_k - u_{k-1}) / h|^2
  double fuel_weight;           // [1/(N s)] weight of the thrust impulse h F_k
};

inline constexpr char kMissionName[] = "reference";

inline constexpr VehicleDefaults kVehicle{
    30.0,   // mass
    10.0,   // length
    1.0,    // width
    9.81,   // gravity
    0.0,    // thrust_min
    600.0,  // thrust_max
    0.4,    // nozzle_max
};

// [x, y, alpha, vx, vy, alpha_rate] initial state
inline constexpr double kInitialState[6] = {100.0, 600.0, 1.04, 0.0, 0.0, 0.0};

// [m] pad position; the target state is [target_x, 0, 0, 0, 0, 0]
inline constexpr double kTargetX = 400.0;

inline constexpr TouchdownDefaults kTouchdown{
    0.5,   // x_err
    0.1,   // vx
    0.5,   // vy
    0.01,  // alpha
    0.02,  // alpha_rate
    30.0,  // t_max
};

inline constexpr PlantDefaults kPlant{
    30.0,  // mass
    10.0,  // length
};

inline constexpr FormulationDefaults kPaperFormulation{
    0.02,                                                  // interval
    {1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0},      // Q
    {0.85, 1.0},                                           // R
    {1000.0, 1000.0, 40000000.0, 1000.0, 5000.0, 5000.0},  // Qf
    {5.0, 10.0},                                           // Rf
    0.0,                                                   // y_ref
    false,                                                 // ground_floor_enabled
    0.0,                                                   // ground_floor
    false,                                                 // alpha_bound_enabled
    0.0,                                                   // alpha_max
    false,                                                 // sink_rate_enabled
    0.0,                                                   // sink_rate_gain
    0.0,                                                   // sink_rate_min
    0.0,                                                   // glide_slope
    0.0,                                                   // glide_offset
    0.0,                                                   // lateral_speed_gain
    0.0,                                                   // lateral_speed_min
    0.0,                                                   // lateral_speed_onset
    0.0,                                                   // braking_gain
    0.0,                                                   // braking_min
    0.0,                                                   // braking_upper_gain
    0.0,                                                   // braking_upper_min
    1000.0,                                                // braking_soft_l1
    1000.0,                                                // braking_soft_l2
    1000.0,                                                // soft_l1
    1000.0,                                                // soft_l2
    0.0,                                                   // thrust_floor
    {0.0, 0.0},                                            // input_rate_weight
    0.0,                                                   // fuel_weight
};

inline constexpr FormulationDefaults kLandingFormulation{
    0.1,                                   // interval
    {0.404, 0.1, 30.0, 4.48, 2.0, 30.0},   // Q
    {0.0001, 3.0},                         // R
    {1.0, 1.0, 100.0, 10.0, 10.0, 100.0},  // Qf
    {0.0, 0.0},                            // Rf
    -150.0,                                // y_ref
    true,                                  // ground_floor_enabled
    -0.1,                                  // ground_floor
    true,                                  // alpha_bound_enabled
    1.1,                                   // alpha_max
    true,                                  // sink_rate_enabled
    0.6,                                   // sink_rate_gain
    0.3,                                   // sink_rate_min
    1.0,                                   // glide_slope
    0.3,                                   // glide_offset
    0.25,                                  // lateral_speed_gain
    0.05,                                  // lateral_speed_min
    0.5,                                   // lateral_speed_onset
    0.0891,                                // braking_gain
    20.7,                                  // braking_min
    0.0,                                   // braking_upper_gain
    0.0,                                   // braking_upper_min
    1000.0,                                // braking_soft_l1
    100.0,                                 // braking_soft_l2
    1000000.0,                             // soft_l1
    10000.0,                               // soft_l2
    10.0,                                  // thrust_floor
    {0.001, 100.0},                        // input_rate_weight
    0.0,                                   // fuel_weight
};

}  // namespace rocket::gen
