// "ipopt": the discretized landing OCP solved to convergence by Ipopt at every control tick (host reference,
// not real-time). Warm start: the previous solution shifted by one tick (states linearly interpolated, inputs
// piecewise constant, the tail repeating the last node); the first tick starts from the SQP's cold-start guess.
// Reports per tick: solve_us = wall time of the Ipopt solve, iterations, cost (NLP objective), status (Ipopt's).
#pragma once

#include <memory>

#include "host_sim/ipopt/ipopt_solver.hpp"
#include "host_sim/sim/controller.hpp"

namespace rocket::sim {

// Moves a plan forward by dt [s] (the same interpolation as mpc::SqpSolver::shift, primal part only).
void shift_plan(double interval, double dt, ipopt::StateTrajectory& x, ipopt::InputTrajectory& u);

// The controller; `options` are the Ipopt options of every tick.
std::unique_ptr<Controller> make_ipopt_controller(const Scenario& scenario,
                                                  const ipopt::IpoptOptions& options = ipopt::IpoptOptions{});

}  // namespace rocket::sim
