// The --out DIR files of a run: log.csv (per tick), summary.json (report + resolved scenario), plots.svg.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim {

// to_json(result.report) plus "scenario_config": the resolved scenario (scenario_to_json).
nlohmann::ordered_json summary_json(const Scenario& scenario, const SimulationResult& result);

// Creates `dir` if needed and writes dir/log.csv, dir/summary.json and dir/plots.svg.
// Throws std::runtime_error naming the path on failure.
void write_run_outputs(const std::string& dir, const Scenario& scenario, const SimulationResult& result);

}  // namespace rocket::sim
