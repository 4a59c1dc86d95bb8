// `rocketsim optimal` (docs/cli.md): the offline fuel-optimal reference (Ipopt, free final time) and the bare
// bound beside it. Without Ipopt in the build the command exits with kExitNotImplemented.
#pragma once

#include <string>

namespace rocket::sim::cli {

// Range of --nodes (equal to ipopt::kMinNodes, ipopt::kMaxNodes).
inline constexpr int kOptimalMinNodes = 4;
inline constexpr int kOptimalMaxNodes = 2000;

struct OptimalCommandOptions {
  std::string scenario_file;  // empty: built-in reference scenario
  bool json = false;          // stdout = one JSON object
  bool quiet = false;         // no progress on stderr
  int nodes = 100;            // N intervals of T / N
  std::string out_dir;        // non-empty: DIR/optimal.csv, DIR/bare.csv, DIR/summary.json
  bool require_solved = false;  // exit 3 unless both problems converged
};

// Returns the exit code; throws CommandError / ScenarioError on bad input.
int run_optimal_command(const OptimalCommandOptions& options);

}  // namespace rocket::sim::cli
