#pragma once
// The landing SQP of the host (double, LandingOcpDims) as the solver tests use it: its OCP state from a
// vehicle state, and distances between inputs in units of the actuator ranges.

#include <cmath>

#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "host_sim/instances/landing_f64.hpp"

namespace rocket::test {

using LandingSolver = mpc::SqpSolver<double, mpc::LandingOcpDims>;

// The OCP state (or state difference) of a vehicle state (difference) [m, m, rad, m/s, m/s, rad/s], with no
// command (change) in flight.
inline LandingSolver::State landing_ocp_state(double x, double y, double alpha, double vx, double vy,
                                              double alpha_rate) {
  model::State<double> s;
  s << x, y, alpha, vx, vy, alpha_rate;
  return LandingSolver::Model::augment(s, model::Input<double>::Zero());
}

// [fraction of the range] the larger of the two inputs' differences, over the ranges of vehicle v.
inline double input_distance(const model::Input<double>& a, const model::Input<double>& b,
                             const model::VehicleParams<double>& v = mpc::landing_config<double>().vehicle) {
  return std::fmax(std::fabs(a[0] - b[0]) / (v.thrust_max - v.thrust_min),
                   std::fabs(a[1] - b[1]) / (2 * v.nozzle_max));
}

}  // namespace rocket::test
