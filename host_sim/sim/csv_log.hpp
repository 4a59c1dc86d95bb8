// Per-tick CSV log: one header line, then one row per control tick (docs/cli.md lists the columns).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "host_sim/sim/simulator.hpp"

namespace rocket::sim {

// Column names in order: t, x, y, alpha, vx, vy, alpha_rate, thrust, nozzle, pred_x .. pred_alpha_rate, status,
// iterations, solve_us, cost, kkt, then thrust_cmd, nozzle_cmd, meas_x .. meas_alpha_rate, lowest_point,
// solver_us, nonfinite, out_of_bounds, plant_clamped.
const std::vector<std::string>& csv_columns();

// thrust/nozzle are the applied command, solve_us the timed Controller::step; empty cells for values the
// controller did not report (no prediction, NaN cost / kkt / solver_us).
void write_csv_header(std::ostream& out);
void write_csv_row(std::ostream& out, const TickRecord& rec);
void write_csv_log(std::ostream& out, const std::vector<TickRecord>& log);

}  // namespace rocket::sim
