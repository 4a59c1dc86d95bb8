#pragma once
// Benchmark bodies of qp_condensing_bench (Google Benchmark), generic in the solver type (any type
// with OcpQpIpm's solve(data, settings, solution)).
//   cold   : solve of the landing QP from the cold start
//   warm   : solve of the receding-horizon successor QP warm-started from the shifted solution
//   setup  : the same cold call with max_iterations = 0 (condensing, start point, residuals,
//            expansion): per-iteration time = (cold - setup) / iterations

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "bench/condensing/condensing_bench_problem.hpp"

namespace rocket::qp::bench {

template <typename Solver, int N>
Solver& bench_solver() {
  static const std::unique_ptr<Solver> s = std::make_unique<Solver>();
  return *s;
}

template <typename Solver, int N>
void bm_cold(benchmark::State& st, int max_iterations) {
  const BenchProblem<N>& p = bench_problem<N>();
  Solver& solver = bench_solver<Solver, N>();
  auto sol = std::make_unique<OcpQpSolution<double, BenchDims<N>>>();
  auto s = default_settings<double>();
  if (max_iterations >= 0) s.max_iterations = max_iterations;
  QpStatus status = QpStatus::InvalidInput;
  for (auto _ : st) {
    status = solver.solve(p.first, s, *sol);
    benchmark::DoNotOptimize(sol->objective);
  }
  st.counters["qp_iters"] = sol->iterations;
  st.counters["solved"] = status == QpStatus::Solved ? 1 : 0;
  st.counters["obj_dev"] = (sol->objective - p.solution.objective) / std::max(1.0, std::fabs(p.solution.objective));
}

template <typename Solver, int N>
void bm_warm(benchmark::State& st) {
  const BenchProblem<N>& p = bench_problem<N>();
  Solver& solver = bench_solver<Solver, N>();
  auto sol = std::make_unique<OcpQpSolution<double, BenchDims<N>>>();
  auto s = default_settings<double>();
  s.warm_start = true;
  QpStatus status = QpStatus::InvalidInput;
  for (auto _ : st) {
    *sol = p.shifted;  // 18-27 kB copy, the same for every solver
    status = solver.solve(p.next, s, *sol);
    benchmark::DoNotOptimize(sol->objective);
  }
  st.counters["qp_iters"] = sol->iterations;
  st.counters["solved"] = status == QpStatus::Solved ? 1 : 0;
}

template <typename Solver, int N>
void register_solver(const std::string& name) {
  const std::string suffix = name + "/N=" + std::to_string(N);
  benchmark::RegisterBenchmark(("cold/" + suffix).c_str(), [](benchmark::State& st) { bm_cold<Solver, N>(st, -1); })
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("setup/" + suffix).c_str(), [](benchmark::State& st) { bm_cold<Solver, N>(st, 0); })
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("warm/" + suffix).c_str(), [](benchmark::State& st) { bm_warm<Solver, N>(st); })
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace rocket::qp::bench
