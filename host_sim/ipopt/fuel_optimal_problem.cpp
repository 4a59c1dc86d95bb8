#include "host_sim/ipopt/fuel_optimal_problem.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "firmware/common/trig.hpp"
#include "host_sim/common/format.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"

namespace rocket::ipopt {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kMinInterval = 1e-3;  // [s] T >= N kMinInterval

FuelOptimalProblem common_problem(const sim::Scenario& scenario, int nodes, const mpc::OcpConfig<double>& landing) {
  FuelOptimalProblem p;
  p.vehicle = landing.vehicle;
  p.x0 = scenario.initial.state;
  p.pad_x = landing.pad_x();
  p.nodes = nodes;
  p.thrust_min = landing.vehicle.thrust_min;
  p.nozzle_max = landing.vehicle.nozzle_max;
  p.touchdown_vy = std::min(landing.sink_rate_min, scenario.touchdown.vy);
  p.t_lower = kMinInterval * static_cast<double>(nodes);
  p.t_upper = scenario.touchdown.t_max;
  return p;
}

}  // namespace

double FuelOptimalTrajectory::fuel_impulse() const {
  double sum = 0.0;
  for (const model::Input<double>& uk : u) sum += uk[gen::kThrust];
  return interval() * sum;
}

FuelOptimalProblem margin_problem(const sim::Scenario& scenario, int nodes) {
  const mpc::OcpConfig<double> landing = sim::ocp_config_from_scenario<double>(scenario, true);
  FuelOptimalProblem p = common_problem(scenario, nodes, landing);
  p.name = "optimal";
  p.thrust_max = kThrustMargin * landing.vehicle.thrust_max;
  p.alpha_max = landing.alpha_bound_enabled ? std::min(landing.alpha_max, kHalfPi) : kHalfPi;
  p.ground_row = true;
  p.sink_rate_row = landing.sink_rate_enabled;
  p.sink_rate_gain = landing.sink_rate_gain;
  p.sink_rate_min = landing.sink_rate_min;
  return p;
}

FuelOptimalProblem flight_rows_problem(const sim::Scenario& scenario, int nodes) {
  const mpc::OcpConfig<double> landing = sim::ocp_config_from_scenario<double>(scenario, true);
  FuelOptimalProblem p = margin_problem(scenario, nodes);
  p.name = "flight_rows";
  p.glide_slope_rows = landing.glide_slope_enabled();
  p.glide_slope = landing.glide_slope;
  p.glide_offset = landing.glide_offset;
  p.lateral_speed_rows = landing.lateral_speed_enabled();
  p.lateral_speed_gain = landing.lateral_speed_gain;
  p.lateral_speed_min = landing.lateral_speed_min;
  return p;
}

FuelOptimalProblem bare_problem(const sim::Scenario& scenario, int nodes) {
  const mpc::OcpConfig<double> landing = sim::ocp_config_from_scenario<double>(scenario, true);
  const FuelOptimalProblem margin = margin_problem(scenario, nodes);
  FuelOptimalProblem p = common_problem(scenario, nodes, landing);
  p.name = "bare";
  p.thrust_max = landing.vehicle.thrust_max;
  p.alpha_max = std::min(std::max(kBareAlphaMax, margin.alpha_max), kHalfPi);
  p.ground_row = false;
  p.sink_rate_row = false;
  return p;
}

std::string check_problem(const FuelOptimalProblem& p) {
  using sim::format_short;
  if (p.nodes < kMinNodes || p.nodes > kMaxNodes) {
    return "--nodes must be in [" + std::to_string(kMinNodes) + ", " + std::to_string(kMaxNodes) + "] (got " +
           std::to_string(p.nodes) + ")";
  }
  const double weight = p.vehicle.mass * p.vehicle.gravity;
  if (!(p.thrust_max > weight)) {
    return p.name + " problem: the thrust bound " + format_short(p.thrust_max) + " N does not exceed the weight " +
           format_short(weight) + " N";
  }
  if (!(std::fabs(p.x0[gen::kAlpha]) < kHalfPi)) {
    return "initial.state[2]: |alpha| must be < pi/2 for the base-corner contact model (got " +
           format_short(p.x0[gen::kAlpha]) + ")";
  }
  if (!(model::lowest_point_height(p.x0, p.vehicle) > 0.0)) {
    return "initial.state: the vehicle already touches the pad (lowest base corner at " +
           format_short(model::lowest_point_height(p.x0, p.vehicle)) + " m)";
  }
  if (!(p.t_upper > p.t_lower)) {
    return "touchdown.t_max must exceed " + format_short(p.t_lower) + " s for " + std::to_string(p.nodes) + " nodes";
  }
  return {};
}

double momentum_bound(const FuelOptimalProblem& p, const FuelOptimalTrajectory& t) {
  const model::State<double>& xN = t.x.back();
  const double dvx = xN[gen::kVx] - p.x0[gen::kVx];
  const double dvy = xN[gen::kVy] - p.x0[gen::kVy] + p.vehicle.gravity * t.T;
  return p.vehicle.mass * std::hypot(dvx, dvy);
}

double corner_height(const model::State<double>& s, const model::VehicleParams<double>& v, double side) {
  const double alpha = s[gen::kAlpha];
  return s[gen::kY] + 0.5 * v.length * (1.0 - ::rocket::math::cos(alpha)) +
         side * 0.5 * v.width * ::rocket::math::sin(alpha);
}

}  // namespace rocket::ipopt
