#pragma once
// The flight controller of the landing formulation in double (FlightController<double, LandingOcpDims>,
// with its SqpSolver and OcpQpIpm), compiled once in landing_f64.cpp and linked by every host library and
// test that flies it. Include this after the firmware headers: the declarations below keep the other
// translation units from compiling the instantiation again (their ROCKET_NOINLINE entry points stay
// calls into landing_f64.cpp).
#include "firmware/app/flight_controller.hpp"
#include "firmware/mpc/ocp_dims.hpp"

namespace rocket {
extern template class qp::OcpQpIpm<double, mpc::LandingOcpDims::Qp>;
extern template class mpc::SqpSolver<double, mpc::LandingOcpDims>;
extern template class app::FlightController<double, mpc::LandingOcpDims>;
}  // namespace rocket
