// ChipmunkPlant: the seed paper's physics, a Chipmunk2D rigid body (the engine under PyMunk).
// A box of the truth's width and length with the model's moment of inertia m L^2 / 12 set explicitly (not the
// box's own, 1 % larger), thrust applied at the nozzle point (L/2 below the centre of mass) along the body
// axis turned by the nozzle angle, gravity, a static ground segment at the pad height with friction and
// restitution. Chipmunk integrates with semi-implicit Euler on a fixed step of kStep (its position error over
// a flight time t is about a t kStep / 2: 0.5 cm after 10 s at 10 m/s^2, inside the 1 cm of the cross-check
// against Rk4Plant). Fuel burn as in Rk4Plant (mass and moment updated every step).
// Touchdown is the first contact of the box with the ground (Chipmunk's collision begin): the state is taken
// there, before the contact impulse, and the engine is cut. The plant then goes on alone for
// `upright_time` [s] with the engine cut and records whether the body stayed upright: |alpha| below the
// static tip-over angle atan(w / L) (past it the body falls about its corner).
// Frames: Chipmunk's world is ours shifted up by L/2 (the centre of mass of the upright body on the pad is
// at height L/2); its angle is counter-clockwise, ours clockwise.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "host_sim/plant/plant.hpp"
#include "host_sim/scenario/scenario.hpp"

struct cpSpace;
struct cpBody;
struct cpShape;

namespace rocket::sim {

class ChipmunkPlant final : public Plant {
 public:
  static constexpr double kStep = 1.0e-4;          // [s] Chipmunk time step
  static constexpr double kGroundFriction = 0.8;   // [-] Coulomb friction of base on pad (product of both shapes')
  static constexpr double kElasticity = 0.0;       // [-] restitution of base on pad (no bounce)
  // Contact solver iterations per step: Chipmunk's default 10 tilt a box dropped flat at 14 m/s by 0.2 rad
  // (sequential impulses on its two corners); 100 keep it at 5e-4 rad.
  static constexpr int kSolverIterations = 100;

  // truth: the simulated vehicle; upright_time [s] >= 0: how long the body must stay upright after contact.
  // Throws std::invalid_argument on bad arguments.
  ChipmunkPlant(const PlantConfig& truth, double upright_time);
  ~ChipmunkPlant() override;
  ChipmunkPlant(const ChipmunkPlant&) = delete;
  ChipmunkPlant& operator=(const ChipmunkPlant&) = delete;

  std::string name() const override { return "chipmunk"; }
  void reset(double t0, const Vec6& s0) override;
  PlantAdvance advance(const Vec2& command, double duration) override;

  double time() const override { return t_; }
  const Vec6& state() const override { return s_; }
  const std::optional<TouchdownEvent>& touchdown() const override { return touchdown_; }
  double lowest_point_height() const override;
  double min_lowest_point_height() const override { return min_height_; }
  const ActuatorClampStats& clamp_stats() const override { return clamps_; }
  double mass() const override { return m_; }
  std::optional<double> fuel_used() const override;
  void set_disturbance(std::shared_ptr<const DisturbanceSource> disturbance) override;

 private:
  struct Space;  // the Chipmunk objects

  // One Chipmunk step under engine thrust [N] and nozzle theta [rad]; true when the body touched the ground.
  bool step(double thrust, double theta);
  Vec6 body_state() const;     // our state of the Chipmunk body
  void record_touchdown();     // the contact state, then the engine-cut roll-out of upright_time
  void set_mass(double m);

  PlantConfig truth_;
  double upright_time_;
  std::unique_ptr<Space> space_;
  std::shared_ptr<const DisturbanceSource> disturbance_;
  double t_ = 0.0;
  Vec6 s_ = Vec6::Zero();
  double m_ = 0.0;
  double min_height_ = 0.0;
  bool contact_ = false;  // set by the collision callback
  Vec6 contact_state_ = Vec6::Zero();
  std::optional<TouchdownEvent> touchdown_;
  ActuatorClampStats clamps_;
};

}  // namespace rocket::sim
