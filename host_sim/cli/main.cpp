// rocketsim: the host program (docs/cli.md). Subcommands simulate, verify, optimal, bench, montecarlo, pil.
// Every subcommand accepts --json (stdout = one JSON object; logs on stderr). Bad input exits non-zero with a
// one-line error on stderr naming the option, file or key.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/cli/bench_command.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/montecarlo_command.hpp"
#include "host_sim/cli/optimal_command.hpp"
#include "host_sim/cli/pil_command.hpp"
#include "host_sim/cli/verify_command.hpp"
#include "host_sim/common/errors.hpp"
#include "host_sim/controllers/registry.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/scenario_error.hpp"

#ifndef ROCKET_VERSION
#define ROCKET_VERSION "unknown"
#endif

namespace {

using rocket::sim::cli::CommandError;
using rocket::sim::cli::ExitCode;

// A finite number (CLI11's PositiveNumber, NonNegativeNumber and Range let NaN through: every comparison with it
// is false). Checked before the range validator that follows it.
const CLI::Validator kFinite(
    [](std::string& value) -> std::string {
      double v = 0.0;
      if (!CLI::detail::lexical_cast(value, v) || !std::isfinite(v)) return "expected a finite number, got '" + value + "'";
      return "";
    },
    "FINITE");

// One line: newlines of library messages become "; ".
std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) {
    s.pop_back();
  }
  std::string out;
  for (const char c : s) {
    if (c == '\n') {
      out += "; ";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out;
}

int report_error(bool json, int code, const std::string& message) {
  const std::string line = one_line(message);
  std::cerr << "rocketsim: error: " << line << std::endl;
  if (json) {
    std::cout << nlohmann::ordered_json{{"error", line}, {"exit_code", code}}.dump() << std::endl;
  }
  return code;
}

std::string controller_footer() {
  std::string text = "Controllers:";
  const auto& reg = rocket::sim::controller_registry();
  for (const std::string& name : reg.names()) {
    text += "\n  " + name + (reg.available(name) ? "" : " (not implemented yet)") + ": " + reg.description(name);
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  bool json_requested = false;
  for (int i = 1; i < argc; ++i) {
    json_requested = json_requested || std::strcmp(argv[i], "--json") == 0;
  }

  CLI::App app{"rocketsim: closed-loop simulation and verification of the rocket landing MPC"};
  app.set_version_flag("--version", std::string("rocketsim ") + ROCKET_VERSION);
  app.require_subcommand(1);

  // simulate
  rocket::sim::cli::SimulateOptions sim;
  double t_max = 0.0;
  CLI::App* simulate = app.add_subcommand("simulate", "closed-loop landing of one scenario");
  simulate->add_option("--scenario", sim.scenario_file, "scenario file (TOML); default: built-in reference")
      ->type_name("FILE");
  simulate->add_option("--controller", sim.controller, "controller (default rti)")
      ->type_name("NAME")
      ->check(CLI::IsMember(rocket::sim::controller_registry().names()));
  simulate->add_option("--plant", sim.plant, "simulated truth (default rk4)")
      ->type_name("NAME")
      ->check(CLI::IsMember(rocket::sim::plant_names()));
  simulate->add_option("--out", sim.out_dir, "write DIR/log.csv, DIR/summary.json and PNG figures")->type_name("DIR");
  CLI::Option* t_max_opt =
      simulate->add_option("--t-max", t_max, "simulated time limit [s] (default: simulation.t_max)")
          ->type_name("SECONDS")
          ->check(kFinite & CLI::PositiveNumber);
  simulate->add_flag("--json", sim.json, "print the report as one JSON object on stdout");
  simulate->add_flag("--quiet", sim.quiet, "no progress messages on stderr");
  simulate->add_flag("--require-landed", sim.require_landed, "exit 3 unless the outcome is landed");
  simulate->add_flag("--print-scenario", sim.print_scenario, "print the resolved scenario (JSON) and exit");
  simulate->footer(controller_footer());

  // verify (docs/verification.md)
  rocket::sim::cli::VerifyCommandOptions ver;
  CLI::App* verify = app.add_subcommand("verify", "converged SQP against Ipopt on the discretized problem");
  verify->add_option("--scenario", ver.scenario_file, "scenario file (TOML)")->type_name("FILE");
  verify->add_flag("--json", ver.json, "print the result as one JSON object on stdout");
  verify->add_option("--samples", ver.samples, "at most N sample states (default: all)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  verify->add_option("--random", ver.random, "random envelope points besides the 64 corners (default 16)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  verify->add_option("--every", ver.every, "trajectory sample period [s] (default 1)")
      ->type_name("SECONDS")
      ->check(kFinite & CLI::PositiveNumber);
  verify->add_option("--lead", ver.lead, "RTI closed loop before an envelope sample [s] (default 1)")
      ->type_name("SECONDS")
      ->check(kFinite & CLI::NonNegativeNumber);
  verify->add_option("--sqp-tol", ver.sqp_tol,
                     "KKT tolerance the SQP runs to (default 1e-12; 0: the flight default, 1e-8)")
      ->type_name("TOL")
      ->check(kFinite & CLI::Range(0.0, 1e-2));
  verify->add_flag("--closed-loop", ver.closed_loop, "also fly the RTI and Ipopt-every-tick landings and compare");
  verify->add_flag("--require-agree", ver.require_agree, "exit 3 unless every sample agrees");
  verify->add_flag("--quiet", ver.quiet, "no per-sample progress on stderr");

  // optimal (docs/cli.md): the fuel-optimal reference and the bare bound (Ipopt)
  rocket::sim::cli::OptimalCommandOptions opt_cmd;
  CLI::App* optimal = app.add_subcommand("optimal", "offline fuel-optimal landing (Ipopt, free final time) and the bare bound");
  optimal->add_option("--scenario", opt_cmd.scenario_file, "scenario file (TOML); default: built-in reference")
      ->type_name("FILE");
  optimal->add_flag("--json", opt_cmd.json, "print the result as one JSON object on stdout");
  optimal->add_option("--nodes", opt_cmd.nodes, "N intervals of T/N (default 100)")
      ->type_name("N")
      ->check(CLI::Range(rocket::sim::cli::kOptimalMinNodes, rocket::sim::cli::kOptimalMaxNodes));
  optimal->add_option("--out", opt_cmd.out_dir, "write DIR/optimal.csv, DIR/bare.csv and DIR/summary.json")
      ->type_name("DIR");
  optimal->add_flag("--require-solved", opt_cmd.require_solved, "exit 3 unless both problems converged");
  optimal->add_flag("--quiet", opt_cmd.quiet, "no progress messages on stderr");

  // bench (docs/cli.md, docs/performance.md); values are range-checked by the runner (bench_runner.cpp)
  rocket::sim::cli::BenchCommandOptions bench_opts;
  bool bench_no_mlock = false;
  CLI::App* bench = app.add_subcommand("bench", "fixed-tick deadline and jitter run of the controller");
  bench->add_option("--ticks", bench_opts.run.ticks, "number of ticks (default 3000)")->type_name("N");
  bench->add_option("--rate", bench_opts.run.rate_hz, "tick rate [Hz], at most 1000 (default 50)")->type_name("HZ");
  bench->add_flag("--json", bench_opts.json, "print the result as one JSON object on stdout");
  bench->add_option("--scenario", bench_opts.scenario_file, "scenario file (TOML); default: built-in reference")
      ->type_name("FILE");
  bench->add_option("--priority", bench_opts.run.priority, "request SCHED_FIFO at this priority (1..99)")
      ->type_name("P");
  bench->add_flag("--no-mlock", bench_no_mlock, "do not mlockall() nor prefault the stack");
  bench->add_option("--cpu", bench_opts.run.cpu, "pin the loop to this CPU")->type_name("C");
  bench->add_option("--load", bench_opts.run.load, "start K busy child processes for the run")->type_name("K");
  bench->add_option("--out", bench_opts.out_dir, "write DIR/bench.csv, DIR/summary.json, DIR/bench_histogram.png")
      ->type_name("DIR");
  bench->add_flag("--quiet", bench_opts.quiet, "no progress messages on stderr");

  // montecarlo (docs/cli.md; host_sim/montecarlo/)
  rocket::sim::cli::MonteCarloOptions mc;
  std::int64_t mc_runs = 0;
  std::int64_t mc_replay = 0;
  CLI::App* montecarlo = app.add_subcommand("montecarlo", "dispersion campaign of landings (and: montecarlo merge)");
  CLI::Option* mc_runs_opt = montecarlo->add_option("--runs", mc_runs, "number of runs (default: the campaign's)")
                                 ->type_name("N")
                                 ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}));
  montecarlo->add_option("--campaign", mc.campaign, "built-in campaign (nominal, stretch, noise, wind, mass, dispersed, faults) or file")
      ->type_name("NAME|FILE");
  montecarlo->add_option("--seed", mc.seed, "campaign seed (default 1)")->type_name("S");
  montecarlo->add_option("--jobs", mc.jobs, "threads (default: the cores)")->type_name("J")->check(CLI::Range(1, 1024));
  montecarlo->add_option("--out", mc.out_dir, "write DIR/rows.csv, summary.json, shard.json, timing.*, figures")
      ->type_name("DIR");
  montecarlo->add_option("--controller", mc.controller, "controller (default rti)")
      ->type_name("NAME")
      ->check(CLI::IsMember(rocket::sim::controller_registry().names()));
  montecarlo->add_option("--plant", mc.plant, "simulated truth (default rk4)")
      ->type_name("NAME")
      ->check(CLI::IsMember(rocket::sim::plant_names()));
  CLI::Option* mc_replay_opt =
      montecarlo->add_option("--replay", mc_replay, "fly run I alone into --out DIR (scenario, log, figures)")
          ->type_name("I")
          ->check(CLI::NonNegativeNumber);
  montecarlo->add_flag("--quiet", mc.quiet, "no progress on stderr");
  montecarlo->add_flag("--print-campaign", mc.print_campaign,
                       "print the campaign file (a built-in's text: a start for one's own) and exit");
  montecarlo->add_option("--shard", mc.shard, "run shard I of K (0 <= I < K): the runs i with i % K == I")
      ->type_name("I/K")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            const auto slash = value.find('/');
            const auto digits = [](const std::string& s) {
              return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos;
            };
            if (slash == std::string::npos || !digits(value.substr(0, slash)) || !digits(value.substr(slash + 1)) ||
                std::stoul(value.substr(0, slash)) >= std::stoul(value.substr(slash + 1))) {
              return "expected I/K with 0 <= I < K, got '" + value + "'";
            }
            return "";
          },
          "I/K"));
  montecarlo->add_flag("--json", mc.json, "print the summary as one JSON object on stdout");
  rocket::sim::cli::MergeOptions merge_opts;
  CLI::App* merge = montecarlo->add_subcommand("merge", "combine shard directories into one campaign output");
  merge->add_option("dirs", merge_opts.dirs, "shard output directories")->required()->type_name("DIR...");
  merge->add_option("--out", merge_opts.out_dir, "output directory")->required()->type_name("DIR");
  merge->add_flag("--json", merge_opts.json, "print the summary as one JSON object on stdout");
  merge->add_flag("--quiet", merge_opts.quiet, "no messages on stderr");

  // pil
  std::string pil_target = "cortex-m7";
  std::string pil_scenario;
  bool pil_json = false;
  CLI::App* pil = app.add_subcommand("pil", "landing with the controller on the emulated flight target");
  pil->add_option("--target", pil_target, "flight target (default cortex-m7)")
      ->type_name("TARGET")
      ->check(CLI::IsMember({"cortex-m7"}));
  pil->add_option("--scenario", pil_scenario, "scenario file (TOML)")->type_name("FILE");
  pil->add_flag("--json", pil_json, "print the result as one JSON object on stdout");
  std::string pil_plant = "rk4";
  pil->add_option("--plant", pil_plant, "simulated truth (default rk4)")
      ->type_name("NAME")
      ->check(CLI::IsMember(rocket::sim::plant_names()));
  std::string pil_firmware;
  pil->add_option("--firmware", pil_firmware, "target image (default: build/cortex-m7/firmware/targets/rocket_pil_mps2)")
      ->type_name("FILE");
  std::string pil_faults_firmware;
  pil->add_option("--faults-firmware", pil_faults_firmware,
                  "fault-scenario image (default: target_faults beside the target image; 'none': skip)")
      ->type_name("FILE");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      return app.exit(e);
    }
    return report_error(json_requested, ExitCode::kExitBadInput, e.what());
  }

  try {
    if (simulate->parsed()) {
      if (t_max_opt->count() > 0) {
        sim.t_max = t_max;
      }
      return rocket::sim::cli::run_simulate(sim);
    }
    if (verify->parsed()) {
      return rocket::sim::cli::run_verify_command(ver);
    }
    if (optimal->parsed()) {
      return rocket::sim::cli::run_optimal_command(opt_cmd);
    }
    if (bench->parsed()) {
      bench_opts.run.lock_memory = !bench_no_mlock;
      return rocket::sim::cli::run_bench_command(bench_opts);
    }
    if (merge->parsed()) {
      return rocket::sim::cli::run_montecarlo_merge(merge_opts);
    }
    if (montecarlo->parsed()) {
      if (mc_runs_opt->count() > 0) {
        mc.runs = mc_runs;
      }
      if (mc_replay_opt->count() > 0) {
        mc.replay = mc_replay;
      }
      return rocket::sim::cli::run_montecarlo(mc);
    }
    if (pil->parsed()) {
      return rocket::sim::cli::run_pil({pil_target, pil_scenario, pil_firmware, pil_json, pil_plant, pil_faults_firmware});
    }
    return report_error(json_requested, ExitCode::kExitBadInput, "a subcommand is required");
  } catch (const CommandError& e) {
    return report_error(json_requested, e.code(), e.what());
  } catch (const rocket::sim::ScenarioError& e) {
    return report_error(json_requested, ExitCode::kExitBadInput, e.what());
  } catch (const rocket::sim::NotImplementedError& e) {
    return report_error(json_requested, ExitCode::kExitNotImplemented, e.what());
  } catch (const rocket::sim::UnknownChoiceError& e) {
    return report_error(json_requested, ExitCode::kExitBadInput, e.what());
  } catch (const std::exception& e) {
    return report_error(json_requested, ExitCode::kExitRuntimeError, e.what());
  }
}
