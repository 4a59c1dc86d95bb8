// Horizon sweep N in {10, 25, 50, 200} (N = 100 is registered by micro_f64.cpp), h = 0.1 s, double.
#include "bench/microbench/micro_kernels.hpp"

namespace rocket::microbench {
namespace {
template <int N>
using SweepDims = mpc::OcpDims<N, gen::LandingFormulationDims::substeps, mpc::kLandingStateBounds,
                               mpc::kLandingGeneralRows, mpc::kLandingRateStates>;
static_assert(std::is_same_v<SweepDims<100>, mpc::LandingOcpDims>, "the sweep varies only N");

const bool registered = [] {
  register_sweep<double, SweepDims<10>>();
  register_sweep<double, SweepDims<25>>();
  register_sweep<double, SweepDims<50>>();
  register_sweep<double, SweepDims<200>>();
  return true;
}();
}  // namespace
}  // namespace rocket::microbench
