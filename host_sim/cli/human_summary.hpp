// Readable summary of a simulate run (printed without --json).
#pragma once

#include <ostream>

#include "host_sim/sim/report.hpp"

namespace rocket::sim::cli {

void print_human_summary(std::ostream& out, const SimulationReport& report);

}  // namespace rocket::sim::cli
