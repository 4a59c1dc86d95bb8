#include "firmware/mpc/ocp_dims.hpp"
#include "host_sim/controllers/mpc_controller.hpp"
#include "host_sim/controllers/mpc_controller_impl.hpp"
#include "host_sim/instances/landing_f64.hpp"

namespace rocket::sim::detail {

std::unique_ptr<Controller> make_landing_double(const std::string& name, app::SolverMode mode) {
  return std::make_unique<MpcController<double, mpc::LandingOcpDims>>(name, mode, true);
}

}  // namespace rocket::sim::detail
