// Full-condensing part of qp_condensing_bench (see qp_condensing_bench.cpp): dense QP in the
// inputs solved by DenseQpIpm, N = 25, 50, 100.

#include <benchmark/benchmark.h>

#include "host_sim/qp_condensing/full_condensing.hpp"
#include "bench/condensing/condensing_bench_common.hpp"

namespace rocket::qp::bench {
namespace {

template <int N>
using Full = FullCondensingQpSolver<double, BenchDims<N>>;

const bool registered = [] {
  register_solver<Full<100>, 100>("full");
  register_solver<Full<50>, 50>("full");
  register_solver<Full<25>, 25>("full");
  return true;
}();

}  // namespace
}  // namespace rocket::qp::bench
