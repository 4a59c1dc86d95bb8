// The fuel-optimal landing problems of `rocketsim optimal` (docs/cli.md): an offline, open-loop reference of
// the least thrust impulse from a scenario's initial state to touchdown on the pad, free final time T.
// Host only; no Ipopt header (the NLP is fuel_optimal_tnlp.hpp, the solver fuel_optimal_solver.hpp).
//
//   minimise    sum_k h F_k,  h = T / N                           [N s] thrust impulse, zero-order-hold inputs
//   subject to  x_{k+1} = F(x_k, u_k, h), k = 0..N-1               the firmware's RK4 (landing substeps), d = 0
//               thrust_min <= F_k <= thrust_max, |theta_k| <= nozzle_max
//               |alpha_k| <= alpha_max                               k = 1..N
//               y_k >= 0                       (ground_row)          k = 1..N
//               vy_k >= -(sink_rate_gain y_k + sink_rate_min)  (sink_rate_row), k = 1..N-1 (k = N: below)
//               h_low(x_k) >= 0, both base corners                  k = 1..N-1 (no contact before T)
//               |x_k - pad_x| <= glide_slope y_k + glide_offset    (glide_slope_rows), k = 1..N-1
//               |vx_k| <= lateral_speed_gain y_k + lateral_speed_min (lateral_speed_rows), k = 1..N-1
//               x_N = [pad_x, 0, 0, 0, vy_N, 0], -touchdown_vy <= vy_N <= 0
//               t_lower <= T <= t_upper
// The touchdown is the first contact of the lowest base corner (docs/conventions.md): y is the height of the
// centre of mass above its height standing upright on the pad, so y_N = 0 with alpha_N = 0 puts the base on
// the pad at T, and the corner rows keep it off the pad at every earlier node.
#pragma once

#include <string>
#include <vector>

#include "firmware/model/model_types.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::ipopt {

// RK4 substeps per interval: the landing formulation's (the discrete model the flight MPC uses).
inline constexpr int kFuelOptimalSubsteps = mpc::LandingOcpDims::substeps;
// Fraction of vehicle.thrust_max the margin problem may use.
inline constexpr double kThrustMargin = 0.85;
// [rad] attitude bound of the bare problem (at least the formulation's alpha_max: the bare problem stays a
// relaxation of the margin problem).
inline constexpr double kBareAlphaMax = 1.1;
// Nodes a problem may have (--nodes).
inline constexpr int kMinNodes = 4;
inline constexpr int kMaxNodes = 2000;

struct FuelOptimalProblem {
  std::string name;                         // "optimal" (margin) or "bare"
  model::VehicleParams<double> vehicle{};   // the model's vehicle (mass, length, width, gravity; its limits unused)
  model::State<double> x0 = model::State<double>::Zero();  // [SI] initial state
  double pad_x = 0.0;                       // [m] target x
  int nodes = 100;                          // N intervals
  double thrust_min = 0.0;                  // [N]
  double thrust_max = 0.0;                  // [N] the upper thrust bound used (with the margin)
  double nozzle_max = 0.0;                  // [rad]
  double alpha_max = 0.0;                   // [rad] |alpha_k| <= alpha_max
  bool ground_row = false;                  // y_k >= 0
  bool sink_rate_row = false;               // vy_k >= -(sink_rate_gain y_k + sink_rate_min)
  double sink_rate_gain = 0.0;              // [1/s]
  double sink_rate_min = 0.0;               // [m/s]
  bool glide_slope_rows = false;            // the glide-slope cone
  double glide_slope = 0.0;                 // [-]
  double glide_offset = 0.0;                // [m]
  bool lateral_speed_rows = false;          // the lateral-speed limit
  double lateral_speed_gain = 0.0;          // [1/s]
  double lateral_speed_min = 0.0;           // [m/s]
  double touchdown_vy = 0.0;                // [m/s] vy_N in [-touchdown_vy, 0]
  double t_lower = 0.0;                     // [s] bounds of T
  double t_upper = 0.0;                     // [s]
};

// A trajectory on N intervals of length h = T / N: x (N + 1 states, x[0] = x0), u (N inputs, held over
// [k h, (k + 1) h)).
struct FuelOptimalTrajectory {
  double T = 0.0;                             // [s]
  std::vector<model::State<double>> x;        // N + 1
  std::vector<model::Input<double>> u;        // N
  double interval() const { return T / static_cast<double>(u.size()); }
  double fuel_impulse() const;                // [N s] sum_k h F_k
};

// The problem with the flight formulation's touchdown rows ([formulation.landing], read through
// ocp_config_from_scenario: sink-rate row and alpha bound when enabled, y >= 0), thrust up to
// kThrustMargin * thrust_max, the terminal vy window [-min(sink_rate_min, touchdown.vy), 0] and
// T <= touchdown.t_max.
FuelOptimalProblem margin_problem(const sim::Scenario& scenario, int nodes);

// The margin problem with the rest of the flight formulation's path rows: the glide-slope cone and the
// lateral-speed limit where [formulation.landing] enables them. The least fuel the flight rows allow.
FuelOptimalProblem flight_rows_problem(const sim::Scenario& scenario, int nodes);

// The same start, pad and terminal conditions with only the input bounds (full thrust_max) and
// |alpha| <= max(kBareAlphaMax, the margin problem's bound); no sink-rate row, no y >= 0 (the corner rows
// stay: they define the touchdown).
FuelOptimalProblem bare_problem(const sim::Scenario& scenario, int nodes);

// Empty, or why the problem cannot be posed (e.g. the start already touches the pad).
std::string check_problem(const FuelOptimalProblem& problem);

// [N s] The vertical and horizontal momentum balance of the discrete model gives, for any feasible point,
//   sum_k h F_k >= m |(vx_N - vx_0, vy_N - vy_0 + g T)|
// (each RK4 stage moves the velocity by (F/m) times a unit vector, minus g: the thrust's average direction
// has norm <= 1). The bound of a trajectory's own end state and T.
double momentum_bound(const FuelOptimalProblem& problem, const FuelOptimalTrajectory& trajectory);

// [m] Lowest-corner heights of the two base corners, y + (L/2)(1 - cos alpha) -/+ (w/2) sin alpha; their
// minimum is model::lowest_point_height.
double corner_height(const model::State<double>& s, const model::VehicleParams<double>& v, double side);

}  // namespace rocket::ipopt
