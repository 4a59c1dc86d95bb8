// Subcommands of the rocketsim program and its exit codes (docs/cli.md).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace rocket::sim::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitRuntimeError = 1,    // failure while running (e.g. cannot write --out)
  kExitBadInput = 2,        // bad option, scenario file or choice
  kExitNotLanded = 3,       // simulate --require-landed and the outcome is not "landed"
  kExitNotImplemented = 4,  // a valid subcommand / controller / plant this build does not provide yet
};

// Error carrying its exit code; what() is the one-line message.
class CommandError : public std::runtime_error {
 public:
  CommandError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const noexcept { return code_; }

 private:
  int code_;
};

struct SimulateOptions {
  std::string scenario_file;  // empty: built-in reference scenario
  std::string controller = "rti";
  std::string plant = "rk4";
  std::string out_dir;  // empty: no files
  bool json = false;
  bool quiet = false;
  bool require_landed = false;
  bool print_scenario = false;  // print the resolved scenario and exit
  std::optional<double> t_max;  // overrides simulation.t_max
};

// Runs `simulate`; returns the exit code. Throws CommandError (and ScenarioError, NotImplementedError,
// UnknownChoiceError) on bad input.
int run_simulate(const SimulateOptions& options);

}  // namespace rocket::sim::cli
