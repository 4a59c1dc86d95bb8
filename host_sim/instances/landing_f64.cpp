// The one translation unit that instantiates the double landing controller (landing_f64.hpp).
#include "host_sim/instances/landing_f64.hpp"

namespace rocket {
template class qp::OcpQpIpm<double, mpc::LandingOcpDims::Qp>;
template class mpc::SqpSolver<double, mpc::LandingOcpDims>;
template class app::FlightController<double, mpc::LandingOcpDims>;
}  // namespace rocket
