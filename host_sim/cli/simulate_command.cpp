// rocketsim simulate: one closed-loop landing.
#include <filesystem>
#include <iostream>

#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/human_summary.hpp"
#include "host_sim/common/format.hpp"
#include "host_sim/controllers/registry.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/scenario_json.hpp"
#include "host_sim/scenario/scenario_loader.hpp"
#include "host_sim/sim/run_output.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim::cli {

int run_simulate(const SimulateOptions& opt) {
  Scenario scenario = opt.scenario_file.empty() ? reference_scenario() : load_scenario(opt.scenario_file);
  if (opt.t_max) {
    scenario.simulation.t_max = *opt.t_max;
    try {
      validate(scenario);
    } catch (const ScenarioError& e) {
      throw CommandError(kExitBadInput, "--t-max: " + e.detail());
    }
  }
  if (opt.print_scenario) {
    std::cout << scenario_to_json(scenario).dump(2) << std::endl;
    return kExitOk;
  }
  std::unique_ptr<Plant> plant = make_plant(opt.plant, scenario);
  std::unique_ptr<Controller> controller = make_controller(opt.controller, scenario);

  if (!opt.quiet) {
    std::cerr << "rocketsim simulate: scenario '" << scenario.name << "', controller " << opt.controller << ", plant "
              << opt.plant << ", t_max " << format_double(scenario.simulation.t_max) << " s\n";
  }
  SimulationOptions sim_opt;
  sim_opt.record_log = !opt.out_dir.empty();
  sim_opt.controller_name = opt.controller;
  sim_opt.plant_name = opt.plant;
  sim_opt.scenario_file = opt.scenario_file;
  const SimulationResult named = simulate(scenario, *controller, *plant, sim_opt);

  if (!opt.out_dir.empty()) {
    PlotResult plots;
    try {
      plots = write_run_outputs(opt.out_dir, scenario, named);
    } catch (const std::exception& e) {
      throw CommandError(kExitRuntimeError, std::string("--out: ") + e.what());
    }
    if (!plots.written) {  // the CSV and JSON are written: a warning, not an error (exit code unchanged)
      std::cerr << "rocketsim simulate: warning: " << plots.warning << "\n";
    }
    if (!opt.quiet) {
      std::cerr << "rocketsim simulate: wrote " << opt.out_dir << "/{log.csv,summary.json";
      for (const std::string& f : plots.files) {
        std::cerr << ',' << std::filesystem::path(f).filename().string();
      }
      std::cerr << "}\n";
    }
  }
  if (opt.json) {
    std::cout << to_json(named.report).dump(2) << std::endl;
  } else {
    print_human_summary(std::cout, named.report);
  }
  if (opt.require_landed && named.report.outcome != Outcome::kLanded) {
    return kExitNotLanded;
  }
  return kExitOk;
}

}  // namespace rocket::sim::cli
