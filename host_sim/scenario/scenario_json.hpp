// The resolved scenario as JSON, nested like the TOML file (every key, defaults filled in).
#pragma once

#include <nlohmann/json.hpp>

#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

nlohmann::ordered_json scenario_to_json(const Scenario& s);

}  // namespace rocket::sim
