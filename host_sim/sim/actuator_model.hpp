// The actuators between the command and the plant (host only): first-order lags of thrust and nozzle
// (disturbance.thrust_lag, nozzle_lag [s]; 0: none) and a nozzle slew-rate limit (disturbance.nozzle_rate_max
// [rad/s]; 0: none). With any of them the output moves every kSubstep and the plant holds each value for that
// long; without them the plant holds the command for the whole period in one advance() (as before the model
// existed, bit for bit).
#pragma once

#include "host_sim/common/types.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

class ActuatorModel {
 public:
  static constexpr double kSubstep = 1.0e-3;  // [s] the actuator output is piecewise constant over this

  // initial: the actuator output [N, rad] at t = 0.
  ActuatorModel(const DisturbanceConfig& d, const Vec2& initial);

  bool active() const { return active_; }
  const Vec2& output() const { return y_; }  // [N, rad]

  // Drives the plant for `duration` [s] towards `command` [N, rad]: the plant's advances combined (applied: the
  // last output held, impulse summed, clamped if any was, touched_down if it happened).
  PlantAdvance advance(Plant& plant, const Vec2& command, double duration);

 private:
  void step_output(const Vec2& command, double dt);

  double thrust_lag_;   // [s]
  double nozzle_lag_;   // [s]
  double nozzle_rate_;  // [rad/s] (0: unlimited)
  bool active_;
  Vec2 y_;
};

}  // namespace rocket::sim
