// The simulated truth: an abstract plant that integrates the vehicle under a zero-order-held command over one
// control period and detects the first ground contact. Implementations: Rk4Plant (rk4_plant.hpp); a rigid-body
// physics plant implements the same interface (ChipmunkPlant, chipmunk_plant.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "host_sim/common/types.hpp"

namespace rocket::sim {

// External force and torque on the body, added to the model dynamics.
struct Wrench {
  double fx = 0.0;      // [N] world frame, on the centre of mass
  double fy = 0.0;      // [N] world frame
  double torque = 0.0;  // [N m] positive clockwise (the sense of alpha)
};

// Source of additive disturbances, evaluated at every integrator stage.
class DisturbanceSource {
 public:
  virtual ~DisturbanceSource();
  // Wrench at time t [s] and true state s.
  virtual Wrench wrench(double t, const Vec6& s) const = 0;
};

// First ground contact of the body (lowest base corner at the pad height).
struct TouchdownEvent {
  double t = 0.0;             // [s] contact time
  Vec6 state = Vec6::Zero();  // state at contact
  double lowest_point = 0.0;  // [m] lowest-point height at the located contact (~0)
  // Plants that simulate the contact itself: whether the body stayed upright for touchdown.upright_time after
  // it, with the engine cut (empty: the plant stops at contact), and its largest |alpha| [rad] meanwhile.
  std::optional<bool> upright;
  double max_tilt_after = 0.0;
};

// Commands that exceeded the plant's actuator limits and were clamped.
struct ActuatorClampStats {
  std::int64_t commands = 0;      // advance() calls that integrated
  std::int64_t clamped = 0;       // of which with any component clamped
  std::int64_t thrust_low = 0;    // thrust < thrust_min
  std::int64_t thrust_high = 0;   // thrust > thrust_max
  std::int64_t nozzle_limit = 0;  // |nozzle| > nozzle_max
};

// What one advance() did.
struct PlantAdvance {
  Vec2 applied = Vec2::Zero();  // [N, rad] command actually held (after clamping)
  double impulse = 0.0;         // [N s] integral of the thrust the engine gave (0 once the propellant is gone)
  bool clamped = false;         // the command was outside the actuator limits
  bool touched_down = false;    // ground contact happened (now or earlier); the plant has stopped
};

class Plant {
 public:
  virtual ~Plant();

  virtual std::string name() const = 0;
  // Starts at time t0 [s] in state s0. A state already in ground contact is a touchdown at t0.
  virtual void reset(double t0, const Vec6& s0) = 0;
  // Holds `command` [N, rad] (finite; clamped to the actuator limits) for `duration` [s] > 0, or until the
  // first ground contact, after which the plant stays at the contact state and further calls do nothing.
  virtual PlantAdvance advance(const Vec2& command, double duration) = 0;

  virtual double time() const = 0;        // [s]
  virtual const Vec6& state() const = 0;  // true state at time()
  virtual const std::optional<TouchdownEvent>& touchdown() const = 0;
  virtual double lowest_point_height() const = 0;      // [m] of state()
  virtual double min_lowest_point_height() const = 0;  // [m] minimum over every integrator point since reset
  virtual const ActuatorClampStats& clamp_stats() const = 0;
  virtual double mass() const = 0;                    // [kg] at time()
  virtual std::optional<double> fuel_used() const = 0;  // [kg] burnt since reset (empty: burns no propellant)
  // Additive disturbance (nullptr = none).
  virtual void set_disturbance(std::shared_ptr<const DisturbanceSource> disturbance) = 0;
};

}  // namespace rocket::sim
