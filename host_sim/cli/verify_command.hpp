// `rocketsim verify` (docs/verification.md): options and entry point. Without Ipopt in the build the command
// exits with kExitNotImplemented.
#pragma once

#include <string>

namespace rocket::sim::cli {

struct VerifyCommandOptions {
  std::string scenario_file;     // empty: built-in reference scenario
  bool json = false;             // stdout = one JSON object
  bool quiet = false;            // no per-sample progress on stderr
  int samples = 0;               // > 0: at most this many samples (spread over trajectory and envelope)
  int random = 16;               // fixed-seed random envelope points (besides the 64 corners)
  double every = 1.0;            // [s] trajectory sample period
  double lead = 1.0;             // [s] RTI closed loop before an envelope sample
  bool closed_loop = false;      // also compare the RTI and Ipopt-every-tick landings
  double sqp_tol = 1e-12;        // KKT tolerance the SQP runs to (0: the flight default, 1e-8)
  bool require_agree = false;    // exit 3 unless every sample agrees
};

// Returns the exit code; throws CommandError / ScenarioError on bad input.
int run_verify_command(const VerifyCommandOptions& options);

}  // namespace rocket::sim::cli
