// A scenario from an already parsed TOML table (for files that embed a scenario, e.g. a campaign's
// [scenario] table). Same rules and messages as load_scenario (scenario_loader.hpp); positions are those of
// the table's nodes in `source`.
#pragma once

#include <string>

#include <toml++/toml.h>

#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

Scenario parse_scenario_table(const toml::table& root, const std::string& source, const Scenario& base);

}  // namespace rocket::sim
