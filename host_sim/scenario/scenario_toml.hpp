// A scenario as scenario-file TOML: every key written, numbers exact (reads back to an equal Scenario).
#pragma once

#include <string>

#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

std::string scenario_to_toml(const Scenario& s);

}  // namespace rocket::sim
