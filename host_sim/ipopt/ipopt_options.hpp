// IpoptOptions (ipopt_solver.hpp) onto an IpoptApplication: the one place both reference solvers (the
// landing OCP's and the fuel-optimal problem's) set Ipopt's options. Internal to host_sim/ipopt (Ipopt's
// headers need exceptions).
#pragma once

#include <IpIpoptApplication.hpp>

#include "host_sim/ipopt/ipopt_solver.hpp"

namespace rocket::ipopt {

// Sets the options and initializes the application (no ipopt.opt file is read); throws std::runtime_error
// when Ipopt rejects them.
void configure_ipopt(Ipopt::IpoptApplication& app, const IpoptOptions& o);

}  // namespace rocket::ipopt
