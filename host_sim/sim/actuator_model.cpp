#include "host_sim/sim/actuator_model.hpp"

#include <algorithm>
#include <cmath>

namespace rocket::sim {

ActuatorModel::ActuatorModel(const DisturbanceConfig& d, const Vec2& initial)
    : thrust_lag_(d.thrust_lag),
      nozzle_lag_(d.nozzle_lag),
      nozzle_rate_(d.nozzle_rate_max),
      active_(d.thrust_lag > 0.0 || d.nozzle_lag > 0.0 || d.nozzle_rate_max > 0.0),
      y_(initial) {}

// Exact first-order response over dt to a target held over it, then the slew-rate limit.
void ActuatorModel::step_output(const Vec2& command, double dt) {
  const auto lag = [dt](double y, double u, double tau) { return tau > 0.0 ? u + (y - u) * std::exp(-dt / tau) : u; };
  y_(gen::kThrust) = lag(y_(gen::kThrust), command(gen::kThrust), thrust_lag_);
  double nozzle = lag(y_(gen::kNozzle), command(gen::kNozzle), nozzle_lag_);
  if (nozzle_rate_ > 0.0) {
    const double max_change = nozzle_rate_ * dt;
    nozzle = y_(gen::kNozzle) + std::clamp(nozzle - y_(gen::kNozzle), -max_change, max_change);
  }
  y_(gen::kNozzle) = nozzle;
}

PlantAdvance ActuatorModel::advance(Plant& plant, const Vec2& command, double duration) {
  if (!active_) {
    y_ = command;
    return plant.advance(command, duration);
  }
  PlantAdvance total;
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / kSubstep - 1e-9)));
  const double dt = duration / steps;
  for (int k = 0; k < steps; ++k) {
    step_output(command, dt);
    const PlantAdvance a = plant.advance(y_, dt);
    total.applied = a.applied;
    total.impulse += a.impulse;
    total.clamped = total.clamped || a.clamped;
    if (a.touched_down) {
      total.touched_down = true;
      break;
    }
  }
  return total;
}

}  // namespace rocket::sim
