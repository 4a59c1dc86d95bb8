#include "host_sim/cli/optimal_command.hpp"

#include "host_sim/cli/commands.hpp"
#include "host_sim/scenario/scenario_loader.hpp"

#if ROCKET_HAVE_IPOPT
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>

#include "host_sim/ipopt/fuel_optimal_report.hpp"
#endif

namespace rocket::sim::cli {

#if ROCKET_HAVE_IPOPT

static_assert(kOptimalMinNodes == ipopt::kMinNodes && kOptimalMaxNodes == ipopt::kMaxNodes, "--nodes range");

int run_optimal_command(const OptimalCommandOptions& opt) {
  const Scenario scenario = opt.scenario_file.empty() ? reference_scenario() : load_scenario(opt.scenario_file);
  ipopt::FuelOptimalReport report;
  try {
    std::function<void(const std::string&)> progress;
    if (!opt.quiet) progress = [](const std::string& line) { std::cerr << line << std::endl; };
    report = ipopt::run_fuel_optimal(scenario, opt.scenario_file, opt.nodes, progress);
  } catch (const std::invalid_argument& e) {
    throw CommandError(kExitBadInput, e.what());
  }
  if (!opt.out_dir.empty()) ipopt::write_fuel_optimal_outputs(opt.out_dir, report);
  if (opt.json) {
    std::cout << ipopt::to_json(report).dump() << std::endl;
  } else {
    ipopt::print_fuel_optimal_summary(std::cout, report);
  }
  const bool both = report.margin.solved && report.bare.solved;
  return (opt.require_solved && !both) ? kExitNotLanded : kExitOk;
}

#else

int run_optimal_command(const OptimalCommandOptions& opt) {
  // The scenario is still read and checked: bad input is exit 2 in every build.
  if (!opt.scenario_file.empty()) (void)load_scenario(opt.scenario_file);
  throw CommandError(kExitNotImplemented,
                     "rocketsim optimal: not implemented yet in this build (built without Ipopt; install coinor-libipopt-dev)");
}

#endif

}  // namespace rocket::sim::cli
