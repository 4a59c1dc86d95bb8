#include "host_sim/controllers/pd_controller.hpp"

#include <algorithm>
#include <cmath>

namespace rocket::sim {

PdController::PdController(const PdGains& gains) : gains_(gains) {}

void PdController::reset(const Scenario& scenario) {
  vehicle_ = scenario.vehicle;
  target_x_ = scenario.target.x;
  arm_ = model::nozzle_arm(vehicle_);
  inertia_ = model::moment_of_inertia(vehicle_);
}

ControllerOutput PdController::step(double /*t*/, const Vec6& s) {
  const PdGains& g = gains_;
  const double ex = s(gen::kX) - target_x_;
  const double ax = std::clamp(-g.kx * ex - g.kvx * s(gen::kVx), -g.ax_max, g.ax_max);
  const double vy_ref = -std::min(g.sink_gain * std::max(s(gen::kY), 0.0) + g.sink_min, g.sink_max);
  const double ay = g.kvy * (vy_ref - s(gen::kVy));

  const double up = std::max(ay + vehicle_.gravity, 0.0);  // [m/s^2] required upward specific force
  const double phi = std::clamp(std::atan2(ax, up), -g.tilt_max, g.tilt_max);
  const double thrust = std::clamp(vehicle_.mass * std::hypot(ax, up), vehicle_.thrust_min, vehicle_.thrust_max);

  const double alpha_acc = g.k_alpha * (phi - s(gen::kAlpha)) - g.k_alpha_rate * s(gen::kAlphaRate);
  double nozzle = 0.0;
  if (thrust > 1e-6 * vehicle_.thrust_max) {
    const double sin_theta = std::clamp(-alpha_acc * inertia_ / (arm_ * thrust), -1.0, 1.0);
    nozzle = std::clamp(std::asin(sin_theta), -vehicle_.nozzle_max, vehicle_.nozzle_max);
  }

  ControllerOutput out;
  out.thrust = thrust;
  out.nozzle = nozzle;
  out.status = "ok";
  out.iterations = 0;
  return out;
}

}  // namespace rocket::sim
