// The --out DIR files of a run: log.csv (per tick), summary.json (report + resolved scenario) and the PNG figures
// of scripts/plots/plot_run.py (host_sim/sim/run_plots.hpp).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/run_plots.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim {

// to_json(result.report) plus "scenario_config": the resolved scenario (scenario_to_json).
nlohmann::ordered_json summary_json(const Scenario& scenario, const SimulationResult& result);

// Creates `dir` if needed, writes dir/log.csv and dir/summary.json, then the figures (write_run_plots with
// `plots`). Throws std::runtime_error naming the path when the CSV or JSON cannot be written; figures that
// cannot be drawn (no python, no matplotlib, script error) are reported in the result, never thrown.
PlotResult write_run_outputs(const std::string& dir, const Scenario& scenario, const SimulationResult& result,
                             const PlotCommand& plots = default_plot_command());

}  // namespace rocket::sim
