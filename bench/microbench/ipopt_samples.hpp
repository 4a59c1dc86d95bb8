// The N = 100 reference-landing samples (micro_f64.cpp) in the form the Ipopt reference takes, so that
// micro_ipopt.cpp does not instantiate the firmware solver again.
#pragma once

#include <vector>

#include "host_sim/ipopt/ipopt_solver.hpp"

namespace rocket::microbench {

struct IpoptSample {
  double t = 0.0;                       // [s] tick of the reference landing
  ipopt::State x0;                      // the measurement the RTI feedback gets
  mpc::OcpConfig<double> config{};
  ipopt::StateTrajectory x_warm{};      // the controller's shifted iterate (warm guess)
  ipopt::InputTrajectory u_warm{};
  ipopt::StateTrajectory x_cold{};      // SqpSolver::cold_start() rollout from x0 (cold guess)
  ipopt::InputTrajectory u_cold{};
};

const std::vector<IpoptSample>& ipopt_samples();

}  // namespace rocket::microbench
