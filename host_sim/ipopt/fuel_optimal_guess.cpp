#include "host_sim/ipopt/fuel_optimal_guess.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rocket::ipopt {
namespace {

// Cubic Hermite from (p0, v0) at t = 0 to (p1, v1) at t = d: position and rate at t (held at p1 after d).
void hermite(double p0, double v0, double p1, double v1, double d, double t, double& p, double& v) {
  if (t >= d) {
    p = p1;
    v = v1;
    return;
  }
  const double s = t / d;
  const double s2 = s * s;
  const double s3 = s2 * s;
  p = (2.0 * s3 - 3.0 * s2 + 1.0) * p0 + (s3 - 2.0 * s2 + s) * d * v0 + (-2.0 * s3 + 3.0 * s2) * p1 +
      (s3 - s2) * d * v1;
  v = ((6.0 * s2 - 6.0 * s) * p0 + (3.0 * s2 - 4.0 * s + 1.0) * d * v0 + (-6.0 * s2 + 6.0 * s) * p1 +
       (3.0 * s2 - 2.0 * s) * d * v1) /
      d;
}

}  // namespace

FuelOptimalTrajectory free_fall_brake_guess(const FuelOptimalProblem& p) {
  const double m = p.vehicle.mass;
  const double g = p.vehicle.gravity;
  const double brake_thrust = m * g + kGuessBrake * (p.thrust_max - m * g);  // [N]
  const double a = brake_thrust / m - g;                                     // [m/s^2] > 0 (check_problem)
  // [m/s] the fastest descent the guess allows at height y: the braking curve sqrt(2 a y), below the sink-rate
  // row's limit where the problem has one, never slower than half the terminal window (or kSlowest)
  constexpr double kSlowest = 0.1;  // [m/s]
  const auto allowed = [&](double y) {
    double v = std::sqrt(2.0 * a * std::max(y, 0.0));
    if (p.sink_rate_row) v = std::min(v, p.sink_rate_gain * std::max(y, 0.0) + p.sink_rate_min);
    return std::max(v, std::max(0.5 * p.touchdown_vy, kSlowest));
  };
  // Vertical profile: free fall until the allowed descent is reached, then track it (thrust clamped to
  // [thrust_min, brake_thrust]), explicit Euler on a fine step until y = 0.
  constexpr double kDt = 1e-3;        // [s]
  constexpr double kTrackGain = 5.0;  // [1/s]
  std::vector<double> ys{p.x0[gen::kY]};
  std::vector<double> vys{p.x0[gen::kVy]};
  std::vector<double> thrusts;
  const double t_cap = p.t_upper;
  while (ys.back() > 0.0 && kDt * static_cast<double>(thrusts.size()) < t_cap) {
    const double y = ys.back();
    const double vy = vys.back();
    const double want = m * (g + kTrackGain * (-allowed(y) - vy));
    const double thrust = std::clamp(want, p.thrust_min, brake_thrust);
    thrusts.push_back(thrust);
    vys.push_back(vy + kDt * (thrust / m - g));
    ys.push_back(y + kDt * vy);
  }
  if (thrusts.empty()) thrusts.push_back(p.thrust_min);  // a start at or below y = 0 (tilted)
  const double T = std::clamp(kDt * static_cast<double>(thrusts.size()), p.t_lower, p.t_upper);
  const auto sample = [&](const std::vector<double>& v, double t) {
    const double f = std::clamp(t / kDt, 0.0, static_cast<double>(v.size() - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(f), v.size() - 1);
    const std::size_t j = std::min(i + 1, v.size() - 1);
    const double w = f - static_cast<double>(i);
    return (1.0 - w) * v[i] + w * v[j];
  };

  const std::size_t n = static_cast<std::size_t>(p.nodes);
  const double h = T / static_cast<double>(p.nodes);
  FuelOptimalTrajectory guess;
  guess.T = T;
  guess.x.resize(n + 1);
  guess.u.resize(n);
  const double t_upright = 0.5 * T;  // [s] the tilt returns to 0 over the first half
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = std::min(h * static_cast<double>(k), T);
    model::State<double> s;
    hermite(p.x0[gen::kX], p.x0[gen::kVx], p.pad_x, 0.0, T, t, s[gen::kX], s[gen::kVx]);
    hermite(p.x0[gen::kAlpha], p.x0[gen::kAlphaRate], 0.0, 0.0, t_upright, t, s[gen::kAlpha], s[gen::kAlphaRate]);
    s[gen::kY] = std::max(0.0, sample(ys, t));
    s[gen::kVy] = sample(vys, t);
    s[gen::kAlpha] = std::clamp(s[gen::kAlpha], -p.alpha_max, p.alpha_max);
    guess.x[k] = s;
  }
  guess.x[0] = p.x0;
  guess.x[n] << p.pad_x, 0.0, 0.0, 0.0, -0.5 * p.touchdown_vy, 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    // the interval's mean thrust of the vertical profile
    const std::size_t i0 = std::min(static_cast<std::size_t>(h * static_cast<double>(k) / kDt), thrusts.size() - 1);
    const std::size_t i1 = std::clamp(static_cast<std::size_t>(h * static_cast<double>(k + 1) / kDt), i0 + 1, thrusts.size());
    double sum = 0.0;
    for (std::size_t i = i0; i < i1; ++i) sum += thrusts[i];
    guess.u[k] << std::clamp(sum / static_cast<double>(i1 - i0), p.thrust_min, p.thrust_max), 0.0;
  }
  return guess;
}

}  // namespace rocket::ipopt
