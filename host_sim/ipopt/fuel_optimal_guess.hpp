// Initial guess of the fuel-optimal NLP (fuel_optimal_problem.hpp). Vertically: free fall until the descent
// reaches the braking curve of a constant deceleration at most of the thrust bound (and, where the problem has
// one, the sink-rate limit), then that curve to the pad, T from this profile; the lateral move to the pad and
// the return to upright as cubic Hermite steps; nozzle centred. It is not dynamically consistent (the
// multiple-shooting NLP does not need it to be) but close enough for Ipopt to converge from it.
#pragma once

#include "host_sim/ipopt/fuel_optimal_problem.hpp"

namespace rocket::ipopt {

// Fraction of the thrust margin above the weight the guess brakes with: F = m g + kGuessBrake (thrust_max - m g).
inline constexpr double kGuessBrake = 0.8;

FuelOptimalTrajectory free_fall_brake_guess(const FuelOptimalProblem& problem);

}  // namespace rocket::ipopt
