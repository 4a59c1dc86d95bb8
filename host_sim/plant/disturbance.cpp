#include "host_sim/plant/disturbance.hpp"

#include <cmath>

namespace rocket::sim {

ScenarioDisturbance::ScenarioDisturbance(const DisturbanceConfig& config) : config_(config) {
  if (has_aerodynamics(config)) aero_.emplace(config);
}

Wrench ScenarioDisturbance::wrench(double t, const Vec6& s) const {
  Wrench w;
  w.fx = config_.wind_force(0);
  w.fy = config_.wind_force(1);
  w.torque = config_.torque;
  const double tau = t - config_.gust_start;
  if (config_.gust_duration > 0.0 && tau >= 0.0 && tau <= config_.gust_duration) {
    constexpr double kTwoPi = 6.283185307179586;
    const double shape = 0.5 * (1.0 - std::cos(kTwoPi * tau / config_.gust_duration));  // [-] 0..1..0
    w.fx += config_.gust_force(0) * shape;
    w.fy += config_.gust_force(1) * shape;
  }
  if (aero_) {
    const Wrench a = aero_->wrench(t, s);
    w.fx += a.fx;
    w.fy += a.fy;
    w.torque += a.torque;
  }
  return w;
}

bool has_forces(const DisturbanceConfig& config) {
  const bool gust = config.gust_duration > 0.0 && !config.gust_force.isZero(0.0);
  return !config.wind_force.isZero(0.0) || config.torque != 0.0 || gust || has_aerodynamics(config);
}

}  // namespace rocket::sim
