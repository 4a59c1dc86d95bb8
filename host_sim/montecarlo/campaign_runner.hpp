// Runs the landings of a campaign (or of one shard of it) on a pool of threads. Each run builds its own
// controller and plant from its scenario, so runs share nothing; the rows come back sorted by run index, the
// same whatever the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "host_sim/montecarlo/campaign.hpp"
#include "host_sim/montecarlo/run_row.hpp"

namespace rocket::sim::mc {

struct RunnerOptions {
  std::string controller = "rti";
  std::string plant = "rk4";
  int jobs = 1;             // worker threads (>= 1)
  std::int64_t shard = 0;   // this shard runs the indices i with i % shard_count == shard
  std::int64_t shard_count = 1;
};

struct Progress {
  std::int64_t done = 0;
  std::int64_t total = 0;
  std::int64_t landed = 0;
  double elapsed_s = 0.0;  // [s] wall clock since the start
};

// Indices of the shard's runs among 0..runs-1.
std::vector<std::int64_t> shard_runs(std::int64_t runs, std::int64_t shard, std::int64_t shard_count);

// Runs `indices`; calls on_progress (from the calling thread) about twice a second and at the end. Throws the
// first exception a run threw (e.g. NotImplementedError for a controller), after the workers stopped.
std::vector<RunRow> run_campaign(const Campaign& campaign, std::uint64_t seed, const std::vector<std::int64_t>& indices,
                                 const RunnerOptions& options,
                                 const std::function<void(const Progress&)>& on_progress = {});

}  // namespace rocket::sim::mc
