#include "host_sim/plant/aerodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "host_sim/common/portable_random.hpp"

namespace rocket::sim {

Aerodynamics::Aerodynamics(const DisturbanceConfig& config) : config_(config) {
  if (!(config.turbulence_std > 0.0)) return;
  // x(k+1) = phi x(k) + sigma sqrt(1 - phi^2) e(k): stationary with standard deviation sigma from the start.
  const double phi = std::exp(-kTurbulenceStep / config.turbulence_time);
  const double drive = config.turbulence_std * std::sqrt(1.0 - phi * phi);
  Xoshiro256ss rng(static_cast<std::uint64_t>(config.seed) + 1U);
  const auto n = static_cast<std::size_t>(kTurbulenceSpan / kTurbulenceStep) + 1;
  turbulence_.reserve(n);
  Vec2 x(config.turbulence_std * rng.normal(), config.turbulence_std * rng.normal());
  for (std::size_t k = 0; k < n; ++k) {
    turbulence_.push_back(x);
    x = phi * x + drive * Vec2(rng.normal(), rng.normal());
  }
}

Vec2 Aerodynamics::air_velocity(double t) const {
  Vec2 w = config_.wind_speed;
  const double tau = t - config_.gust_start;
  if (config_.gust_duration > 0.0 && tau >= 0.0 && tau <= config_.gust_duration) {
    constexpr double kTwoPi = 6.283185307179586;
    w += config_.gust_speed * (0.5 * (1.0 - std::cos(kTwoPi * tau / config_.gust_duration)));
  }
  if (!turbulence_.empty()) {
    const double u = std::clamp(t / kTurbulenceStep, 0.0, static_cast<double>(turbulence_.size() - 1));
    const auto k = std::min(static_cast<std::size_t>(u), turbulence_.size() - 2);
    const double f = u - static_cast<double>(k);
    w += (1.0 - f) * turbulence_[k] + f * turbulence_[k + 1];
  }
  return w;
}

Wrench Aerodynamics::wrench(double t, const Vec6& s) const {
  const double alpha = s(gen::kAlpha);
  const Vec2 axis(std::sin(alpha), std::cos(alpha));     // tail to nose
  const Vec2 across(std::cos(alpha), -std::sin(alpha));  // to the body's right
  const Vec2 v_rel = Vec2(s(gen::kVx), s(gen::kVy)) - air_velocity(t);
  const double va = v_rel.dot(axis);
  const double vn = v_rel.dot(across);
  const double q = 0.5 * config_.air_density;
  const Vec2 force = -q * (config_.drag_area_axial * std::abs(va) * va * axis +
                           config_.drag_area_normal * std::abs(vn) * vn * across);
  const Vec2 arm = config_.cp_offset * axis;  // centre of mass -> centre of pressure
  Wrench w;
  w.fx = force(0);
  w.fy = force(1);
  w.torque = -(arm(0) * force(1) - arm(1) * force(0));  // clockwise-positive
  return w;
}

bool has_aerodynamics(const DisturbanceConfig& config) {
  return config.drag_area_axial > 0.0 || config.drag_area_normal > 0.0;
}

}  // namespace rocket::sim
