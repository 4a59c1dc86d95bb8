// `rocketsim bench`: fixed-tick deadline and jitter run of the controller (docs/cli.md, docs/performance.md).
#pragma once

#include <string>

#include "host_sim/bench/bench_runner.hpp"

namespace rocket::sim::cli {

struct BenchCommandOptions {
  bench::BenchOptions run;    // ticks, rate, priority, mlock, cpu, load
  std::string scenario_file;  // empty: built-in reference scenario
  std::string out_dir;        // empty: no files; else DIR/bench.csv, DIR/summary.json, DIR/bench_histogram.png
  bool json = false;
  bool quiet = false;
};

// Runs the bench; returns the exit code. Throws CommandError (bad option: kExitBadInput; --out not writable:
// kExitRuntimeError) and ScenarioError.
int run_bench_command(const BenchCommandOptions& options);

}  // namespace rocket::sim::cli
