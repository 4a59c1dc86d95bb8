// Double-precision kernels at the landing sizes (N = 100), the N = 100 point of the horizon sweep, and the
// Ipopt comparison samples (one firmware instantiation in this translation unit).
#include "bench/microbench/ipopt_samples.hpp"
#include "bench/microbench/micro_kernels.hpp"

namespace rocket::microbench {

namespace {
using Dims = mpc::LandingOcpDims;

const bool registered = [] {
  register_kernels<double, Dims>("f64");
  register_sweep<double, Dims>();
  return true;
}();
}  // namespace

const std::vector<IpoptSample>& ipopt_samples() {
  static const std::vector<IpoptSample> out = [] {
    std::vector<IpoptSample> v;
    for (const auto& s : KernelData<double, Dims>::samples()) {
      IpoptSample is;
      is.t = s.t;
      is.x0 = s.x_next;
      is.config = s.solver->config();
      for (std::size_t k = 0; k < is.x_warm.size(); ++k) is.x_warm[k] = s.solver->states()[k];
      for (std::size_t k = 0; k < is.u_warm.size(); ++k) is.u_warm[k] = s.solver->inputs()[k];
      auto cold = std::make_unique<mpc::SqpSolver<double, Dims>>(*s.solver);
      cold->cold_start(s.x_next);
      for (std::size_t k = 0; k < is.x_cold.size(); ++k) is.x_cold[k] = cold->states()[k];
      for (std::size_t k = 0; k < is.u_cold.size(); ++k) is.u_cold[k] = cold->inputs()[k];
      v.push_back(is);
    }
    return v;
  }();
  return out;
}

}  // namespace rocket::microbench
