// Wind as a velocity field and the drag it makes on the body (host only; keys in docs/cli.md, [disturbance]).
//   air velocity  w(t) = wind_speed + gust_speed * 0.5 (1 - cos(2 pi (t - gust_start) / gust_duration)) during the
//                 gust + turbulence(t)                                                    [m/s] world frame
//   turbulence:   per axis a first-order Gauss-Markov process (the low-order form of the Dryden model) of standard
//                 deviation turbulence_std [m/s] and correlation time turbulence_time [s], drawn every
//                 kTurbulenceStep from the portable generator seeded by disturbance.seed + 1 and interpolated
//                 linearly, so it is a continuous function of t that every RK4 stage can evaluate
//   drag:         the air velocity relative to the body, v_rel = v - w, resolved on the body axis
//                 a = (sin alpha, cos alpha) and across it n = (cos alpha, -sin alpha):
//                 F = -1/2 rho [ CA_axial |v_a| v_a a + CA_normal |v_n| v_n n ]
//                 with drag areas CA = C_D * area [m^2], acting at the centre of pressure cp_offset [m] along the body
//                 axis from the centre of mass (positive towards the nose), hence also a torque.
// The drag acts on the body's own motion too (still air with drag areas set drags a falling vehicle); the
// controller's model has none of it.
#pragma once

#include <vector>

#include "host_sim/plant/plant.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

class Aerodynamics final : public DisturbanceSource {
 public:
  static constexpr double kTurbulenceStep = 0.01;  // [s]
  static constexpr double kTurbulenceSpan = 600.0;  // [s] turbulence is drawn for this long (held after it)

  explicit Aerodynamics(const DisturbanceConfig& config);
  // The drag force [N] (world frame, at the centre of mass) and torque [N m] (clockwise) at time t, state s.
  Wrench wrench(double t, const Vec6& s) const override;
  // Air velocity [m/s] at time t, world frame.
  Vec2 air_velocity(double t) const;

 private:
  DisturbanceConfig config_;
  std::vector<Vec2> turbulence_;  // samples every kTurbulenceStep from t = 0 (empty: none)
};

// True when the configuration makes any aerodynamic force (a drag area is set).
bool has_aerodynamics(const DisturbanceConfig& config);

}  // namespace rocket::sim
