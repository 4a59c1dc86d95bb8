// One row of a campaign's rows.csv (docs/cli.md, `rocketsim montecarlo`): a run's start, dispersions and
// outcome. Numbers are written so that they read back to the same double (the merged summary of shards is
// then the single-process summary, bit for bit).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/montecarlo/sampler.hpp"
#include "host_sim/sim/report.hpp"

namespace rocket::sim::mc {

struct RunRow {
  std::int64_t run = 0;
  std::uint64_t seed = 0;  // the campaign seed (replay: --seed S --replay run)
  std::string outcome;     // landed, hard_landing, timeout, diverged
  Vec6 initial = Vec6::Zero();
  RunDispersion dispersion;
  std::optional<TouchdownReport> touchdown;
  double min_height = 0.0;             // [m]
  double fuel_impulse = 0.0;           // [N s] integral of the applied thrust
  std::optional<double> fuel_used;     // [kg] (empty: the plant burns no propellant)
  // The navigation filter (empty without one): mean NIS, its degrees of freedom and sample count, and the
  // final mass estimate minus the plant's mass [kg].
  std::optional<double> nis_mean;
  int nis_dof = 0;
  std::int64_t nis_samples = 0;
  std::optional<double> mass_error;
  std::int64_t ticks = 0;
  std::int64_t nonfinite_commands = 0;
  std::int64_t command_bounds_violated = 0;
  std::int64_t plant_clamps = 0;
  std::string statuses;       // "name:count;..." of the controller statuses
  std::string failed_checks;  // [touchdown] keys that failed, ';'-separated
  std::string detail;         // the outcome's one-line description
  // Not in rows.csv (timing.csv): wall-clock figures.
  double wall_s = 0.0;         // [s] the run
  double worst_tick_us = 0.0;  // [us] its longest controller step
};

RunRow make_row(const RunSpec& spec, std::uint64_t seed, const SimulationReport& report);

// The CSV header line (no newline) and one row.
std::string csv_header();
void write_csv_row(std::ostream& out, const RunRow& row);

// Reads rows.csv written by write_csv_row; throws std::runtime_error naming `source` and the line.
std::vector<RunRow> read_csv_rows(std::istream& in, const std::string& source);

}  // namespace rocket::sim::mc
