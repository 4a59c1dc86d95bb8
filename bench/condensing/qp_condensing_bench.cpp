// Condensing benchmark (not a test): stage-wise Riccati IPM vs partial condensing (block sizes 2,
// 4, 5, 10) vs full condensing (qp_condensing_bench_full.cpp) on landing-sized QPs, N = 25, 50,
// 100. Reproduce the table of docs/condensing.md with
//   qp_condensing_bench --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
// (Release build). Block sizes that do not divide N are skipped.

#include <benchmark/benchmark.h>

#include "firmware/qp/ipm.hpp"
#include "host_sim/qp_condensing/partial_condensing.hpp"
#include "bench/condensing/condensing_bench_common.hpp"

namespace rocket::qp::bench {
namespace {

template <int N>
using Stage = OcpQpIpm<double, BenchDims<N>>;
template <int N, int NB>
using Partial = PartialCondensingQpSolver<double, BenchDims<N>, NB>;

const bool registered = [] {
  register_solver<Stage<100>, 100>("stagewise");
  register_solver<Partial<100, 2>, 100>("partial2");
  register_solver<Partial<100, 4>, 100>("partial4");
  register_solver<Partial<100, 5>, 100>("partial5");
  register_solver<Partial<100, 10>, 100>("partial10");
  register_solver<Stage<50>, 50>("stagewise");
  register_solver<Partial<50, 2>, 50>("partial2");
  register_solver<Partial<50, 5>, 50>("partial5");
  register_solver<Partial<50, 10>, 50>("partial10");
  register_solver<Stage<25>, 25>("stagewise");
  register_solver<Partial<25, 5>, 25>("partial5");
  return true;
}();

}  // namespace
}  // namespace rocket::qp::bench

BENCHMARK_MAIN();
