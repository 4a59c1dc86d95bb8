// Single-precision kernels at the landing sizes (N = 100), as the Cortex-M4F build runs them.
#include "bench/microbench/micro_kernels.hpp"

namespace rocket::microbench {
namespace {
const bool registered = [] {
  register_kernels<float, mpc::LandingOcpDims>("f32");
  return true;
}();
}  // namespace
}  // namespace rocket::microbench
