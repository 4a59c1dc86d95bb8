// Scenario files (TOML, docs/cli.md): every key optional, defaulting to the reference scenario; unknown keys,
// wrong types, wrong array lengths, non-finite and out-of-range values are errors.
#pragma once

#include <string>
#include <string_view>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_error.hpp"

namespace rocket::sim {

// Reads and validates the scenario file at `path`; keys not given keep their value from reference_scenario()
// ([plant] keys default to the file's [vehicle] values, simulation.t_max to touchdown.t_max).
// Throws ScenarioError whose what() is one line "<path>[:line:col]: <problem naming the full key>".
Scenario load_scenario(const std::string& path);

// Same, from TOML text; `source` names it in messages. Keys not given keep their value from `base`
// (except [plant] and simulation.t_max, as above).
Scenario parse_scenario(std::string_view text, const std::string& source);
Scenario parse_scenario(std::string_view text, const std::string& source, const Scenario& base);

}  // namespace rocket::sim
