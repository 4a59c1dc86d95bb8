#include "host_sim/montecarlo/campaign_runner.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "host_sim/controllers/registry.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim::mc {

std::vector<std::int64_t> shard_runs(std::int64_t runs, std::int64_t shard, std::int64_t shard_count) {
  std::vector<std::int64_t> out;
  for (std::int64_t i = shard; i < runs; i += shard_count) {
    out.push_back(i);
  }
  return out;
}

std::vector<RunRow> run_campaign(const Campaign& campaign, std::uint64_t seed, const std::vector<std::int64_t>& indices,
                                 const RunnerOptions& options, const std::function<void(const Progress&)>& on_progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::vector<RunRow> rows(indices.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> done{0};
  std::atomic<std::int64_t> landed{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  std::exception_ptr error;

  const auto worker = [&]() {
    for (;;) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= indices.size() || stop.load()) {
        break;
      }
      try {
        const RunSpec spec = sample_run(campaign, seed, indices[slot]);
        validate(spec.scenario);  // load_campaign checked the box corners; a ScenarioError here stops the run
        std::unique_ptr<Plant> plant = make_plant(options.plant, spec.scenario);
        std::unique_ptr<Controller> controller = make_controller(options.controller, spec.scenario);
        SimulationOptions sim;
        sim.record_log = false;
        sim.controller_name = options.controller;
        sim.plant_name = options.plant;
        const SimulationResult result = simulate(spec.scenario, *controller, *plant, sim);
        rows[slot] = make_row(spec, seed, result.report);
        landed += result.report.outcome == Outcome::kLanded ? 1 : 0;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) {
          error = std::current_exception();
        }
        stop = true;
      }
      ++done;
      finished.notify_one();
    }
  };

  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(indices.size(), 1))));
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(jobs));
  for (int j = 0; j < jobs; ++j) {
    pool.emplace_back(worker);
  }
  const auto report = [&]() {
    if (on_progress) {
      on_progress(Progress{done.load(), static_cast<std::int64_t>(indices.size()), landed.load(),
                           std::chrono::duration<double>(Clock::now() - start).count()});
    }
  };
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (done.load() < static_cast<std::int64_t>(indices.size()) && !stop.load()) {
      finished.wait_for(lock, std::chrono::milliseconds(500));
      lock.unlock();
      report();
      lock.lock();
    }
  }
  for (std::thread& t : pool) {
    t.join();
  }
  report();
  if (error) {
    std::rethrow_exception(error);
  }
  return rows;
}

}  // namespace rocket::sim::mc
