// Rk4Plant: the generated continuous model (firmware/generated/rocket_dynamics.hpp, via
// firmware/model/continuous_model.hpp) integrated with classical RK4 on its own fine step, independent of the
// controller's discretization, with the command held over each advance() (zero-order hold).
// Ground contact is the lowest base corner (model::lowest_point_height) reaching the pad; its time is located
// inside the fine step by re-integrating from the step start with a shorter step (root of h_low(tau)).
// With fuel burn ([plant] isp, dry_mass) the mass is a seventh integrated state, mdot = -F / (isp g0), and the
// model's parameters (mass, hence the inertia m L^2 / 12) follow it at every RK4 stage. A stage at or below the
// dry mass gives no thrust; the step that crosses it ends clamped at the dry mass (its thrust over-counted by
// less than one fine step of burn).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/plant_actuators.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

class Rk4Plant final : public Plant {
 public:
  // Contact-time tolerance [s] of the touchdown root-find.
  static constexpr double kContactTimeTolerance = 1.0e-12;
  static constexpr double kStandardGravity = sim::kStandardGravity;  // [m/s^2] of the specific impulse

  // The body's state and mass at one integration point.
  struct Point {
    Vec6 s = Vec6::Zero();  // [x, y, alpha, vx, vy, alpha_rate] SI, world frame
    double m = 0.0;         // [kg]
  };

  // truth: simulated vehicle (model parameters, actuator limits, fuel burn). max_step [s] > 0: largest RK4
  // step; each advance() uses ceil(duration / max_step) equal steps. Throws std::invalid_argument on bad
  // arguments (as scenario validation would reject them).
  Rk4Plant(const PlantConfig& truth, double max_step);
  // A plant that burns no propellant.
  Rk4Plant(const VehicleConfig& truth, double max_step);

  std::string name() const override { return "rk4"; }
  void reset(double t0, const Vec6& s0) override;
  PlantAdvance advance(const Vec2& command, double duration) override;

  double time() const override { return t_; }
  const Vec6& state() const override { return s_; }
  const std::optional<TouchdownEvent>& touchdown() const override { return touchdown_; }
  double mass() const override { return m_; }
  std::optional<double> fuel_used() const override;
  double lowest_point_height() const override;
  double min_lowest_point_height() const override { return min_height_; }
  const ActuatorClampStats& clamp_stats() const override { return clamps_; }
  void set_disturbance(std::shared_ptr<const DisturbanceSource> disturbance) override;

  const PlantConfig& truth() const { return truth_; }
  double max_step() const { return max_step_; }
  // Command clamped to the actuator limits [thrust_min, thrust_max] x [-nozzle_max, nozzle_max].
  Vec2 clamp(const Vec2& command) const;
  // [N] thrust the engine gives for command thrust F at mass m (0 at or below the dry mass).
  double engine_thrust(double F, double m) const;
  // [sdot, mdot]: generated model at mass m plus the disturbance acceleration, and the burn rate [kg/s].
  Point derivative(double t, const Point& p, const Vec2& u) const;
  // One classical RK4 step of length h [s] from point p at time t [s], u held; the mass ends >= dry mass.
  Point rk4_step(double t, const Point& p, const Vec2& u, double h) const;
  // Lowest-point height [m] of state s of this vehicle.
  double contact_height(const Vec6& s) const;

 private:
  // Contact time offset tau in (0, h] where h_low(rk4_step(t, s, u, tau)) = 0, given h_low(s) > 0 and
  // h_low(rk4_step(t, s, u, h)) <= 0 (Illinois false position on the bracket).
  double locate_contact(double t, const Point& p, const Vec2& u, double h, double g0, double g1) const;
  void record_touchdown(double t, const Point& p);

  PlantConfig truth_;
  model::ModelParams<double> params_;  // p = [mass, length, gravity] at the wet mass
  double inertia_per_mass_;            // [m^2] I / m
  double max_step_;
  std::shared_ptr<const DisturbanceSource> disturbance_;
  double t_ = 0.0;
  Vec6 s_ = Vec6::Zero();
  double m_ = 0.0;  // [kg] current mass
  double min_height_ = 0.0;
  std::optional<TouchdownEvent> touchdown_;
  ActuatorClampStats clamps_;
};

}  // namespace rocket::sim
