// rocketsim montecarlo: dispersion campaigns, their shards and their merge (docs/cli.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rocket::sim::cli {

struct MonteCarloOptions {
  std::string campaign = "nominal";  // built-in name or campaign file
  std::optional<std::int64_t> runs;  // default: the campaign's runs
  std::uint64_t seed = 1;
  int jobs = 0;            // 0: the number of cores
  std::string shard;       // "I/K"; empty: the whole campaign
  std::string out_dir;     // empty: no files
  std::string controller = "rti";
  std::string plant = "rk4";
  std::optional<std::int64_t> replay;  // run index to fly alone (needs out_dir)
  bool json = false;
  bool quiet = false;
  bool print_campaign = false;  // print the campaign file's text (a built-in's, to start one's own from) and stop
};

struct MergeOptions {
  std::vector<std::string> dirs;  // shard output directories
  std::string out_dir;
  bool json = false;
  bool quiet = false;
};

// Return the exit code; throw CommandError / ScenarioError / NotImplementedError on bad input.
int run_montecarlo(const MonteCarloOptions& options);
int run_montecarlo_merge(const MergeOptions& options);

}  // namespace rocket::sim::cli
