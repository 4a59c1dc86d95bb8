// Ipopt (IpoptLandingSolver, the same N = 100 OCP) on the same samples as the firmware kernels, in the same
// binary and run: ipopt/solve/t:<s>/warm:1 starts from the controller's shifted iterate with Ipopt's warm-start
// options, warm:0 from the cold_start() rollout with Ipopt's default initialization.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "bench/microbench/ipopt_samples.hpp"

namespace rocket::microbench {
namespace {

void bm_ipopt(benchmark::State& st) {
  const std::vector<IpoptSample>& samples = ipopt_samples();
  const IpoptSample* s = &samples.front();
  for (const IpoptSample& c : samples) {
    if (std::fabs(c.t - static_cast<double>(st.range(0))) < std::fabs(s->t - static_cast<double>(st.range(0)))) s = &c;
  }
  const bool warm = st.range(1) != 0;
  ipopt::IpoptOptions opt;
  opt.warm_start = warm;
  auto solver = std::make_unique<ipopt::IpoptLandingSolver>(s->config, opt);
  ipopt::IpoptResult r;
  for (auto _ : st) {
    r = warm ? solver->solve(s->x0, s->x_warm, s->u_warm) : solver->solve(s->x0, s->x_cold, s->u_cold);
    benchmark::DoNotOptimize(r.objective);
  }
  st.counters["ipopt_it"] = r.iterations;
  st.counters["solved"] = r.solved ? 1 : 0;
  st.counters["ipopt_us"] = r.solve_us;  // Ipopt's own timing of OptimizeTNLP (last call)
}

const bool registered = [] {
  auto* b = benchmark::RegisterBenchmark("ipopt/solve", &bm_ipopt);
  b->ArgNames({"t", "warm"})->Unit(benchmark::kMillisecond)->Iterations(2);
  for (const long t : {2L, 10L, 20L}) {
    for (const int w : {1, 0}) b->Args({t, w});
  }
  return true;
}();

}  // namespace
}  // namespace rocket::microbench
