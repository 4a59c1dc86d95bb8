// The report of `rocketsim optimal` (docs/cli.md): the fuel-optimal reference with the flight formulation's
// touchdown rows and the thrust margin, and the bare bound beside it, solved for one scenario; its JSON,
// its readable summary and its trajectory CSV files. No Ipopt header.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/ipopt/fuel_optimal_problem.hpp"
#include "host_sim/ipopt/fuel_optimal_solver.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::ipopt {

// The touchdown state x_N against the scenario's [touchdown] tolerances.
struct TouchdownCheck {
  double x_err = 0.0;       // [m] x_N - pad x
  double vx = 0.0;          // [m/s]
  double vy = 0.0;          // [m/s]
  double alpha = 0.0;       // [rad]
  double alpha_rate = 0.0;  // [rad/s]
  bool within_tolerances = false;  // every |.| within [touchdown] and T <= touchdown.t_max
};

struct FuelOptimalReport {
  std::string scenario;       // scenario name
  std::string scenario_file;  // empty: built-in reference
  int nodes = 0;
  int substeps = 0;           // RK4 substeps per interval
  sim::TouchdownConfig tolerances;
  FuelOptimalProblem margin_problem;
  FuelOptimalProblem bare_problem;
  FuelOptimalProblem flight_rows_problem;
  FuelOptimalResult margin;
  FuelOptimalResult bare;
  FuelOptimalResult flight_rows;
  TouchdownCheck margin_touchdown;
  TouchdownCheck bare_touchdown;
  TouchdownCheck flight_rows_touchdown;
  IpoptOptions options;
  double wall_s = 0.0;        // [s] all solves
};

// Poses the three problems (throws std::invalid_argument with check_problem's message when one cannot be
// posed) and solves them, each first from its free-fall-then-brake guess; then the margin problem from the bare
// solution if it did not converge, the bare problem from the margin solution (feasible for it: the bare
// problem is a relaxation) if it did not converge or ended above the margin problem's fuel, and the
// flight-rows problem from the margin solution if it did not converge. Each result is the converged solve of
// least fuel. `progress` (optional) receives one line per solve.
FuelOptimalReport run_fuel_optimal(const sim::Scenario& scenario, const std::string& scenario_file, int nodes,
                                   const std::function<void(const std::string&)>& progress = {});

TouchdownCheck check_touchdown(const FuelOptimalProblem& problem, const FuelOptimalResult& result,
                               const sim::TouchdownConfig& tolerances);

nlohmann::ordered_json to_json(const FuelOptimalReport& report);

// One line per result (and one for the scenario), as the other subcommands print.
void print_fuel_optimal_summary(std::ostream& out, const FuelOptimalReport& report);

// DIR/optimal.csv, DIR/bare.csv and DIR/flight_rows.csv (solved problems only): t, x, y, alpha, vx, vy,
// alpha_rate, thrust, nozzle, one row per node (the input held from that node on; empty at the last node),
// and DIR/summary.json.
// Throws std::runtime_error when DIR cannot be written.
void write_fuel_optimal_outputs(const std::string& dir, const FuelOptimalReport& report);

}  // namespace rocket::ipopt
