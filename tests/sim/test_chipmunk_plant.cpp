// ChipmunkPlant (the rigid-body plant): the same commands flown on it and on Rk4Plant agree away from the ground,
// contact is found at the closed-form time and judged before its impulse, the engine cut after contact leaves an
// upright body standing and a tilted one falling, the inertia is the model's, fuel burns as on Rk4Plant.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "host_sim/plant/chipmunk_plant.hpp"
#include "host_sim/plant/disturbance.hpp"
#include "host_sim/plant/rk4_plant.hpp"

namespace rocket::sim {
namespace {

constexpr double kPeriod = 0.02;  // [s]

PlantConfig truth() { return reference_scenario().plant; }

Vec6 state(double x, double y, double alpha, double vx, double vy, double alpha_rate) {
  Vec6 s;
  s << x, y, alpha, vx, vy, alpha_rate;
  return s;
}

TEST(ChipmunkPlant, AgreesWithTheRk4PlantAwayFromTheGround) {
  // 10 s of a varying command from a tilted, moving start, far above the pad, compared at every tick.
  // Chipmunk 7 steps explicit Euler (positions with the old velocities, then velocities with the forces of
  // the step's start); Rk4Plant at 1 ms errs by < 1e-9 m (test_rk4_plant.cpp). Both hold each command for the period.
  //   attitude: the angular acceleration -6 F sin(theta) / (m L) depends on the command only, so it is constant
  //     over each period and Euler's rate is exact; the angle then errs by kStep / 2 x |omega(t) - omega(0)|,
  //     and |omega(t) - omega(0)| <= integral of 6 F |sin theta| / (m L) dt < 0.42 rad/s for this command
  //     (0.31 rad/s reached): <= 2.1e-5 rad. Bound: kStep / 2 x 1 rad/s = 5e-5 rad, 2.4 x the derived one.
  //   position: kStep / 2 x |v(t) - v(0)| from the position update, plus as much again from the velocity's lag
  //     (the thrust turns with alpha within a period): about kStep x |v(t) - v(0)|. vx goes 2 -> 72 m/s as
  //     the body tips from 0.3 to 1.4 rad: about 7 mm (a double-precision re-run of both schemes outside the
  //     project gave 6.5 mm at t = 10 s). 1 cm holds it with 1.5 x; an integrator of first order in the
  //     period (0.02 s) instead of kStep would err by metres.
  const PlantConfig v = truth();
  ChipmunkPlant chip(v, 2.0);
  Rk4Plant rk4(v, 0.001);
  const Vec6 s0 = state(300.0, 600.0, 0.3, 2.0, -10.0, 0.05);
  chip.reset(0.0, s0);
  rk4.reset(0.0, s0);
  double worst_position = 0.0;
  double worst_alpha = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double t = k * kPeriod;
    const Vec2 u(300.0 + 200.0 * std::sin(t), 0.05 * std::cos(2.0 * t));
    chip.advance(u, kPeriod);
    rk4.advance(u, kPeriod);
    ASSERT_FALSE(chip.touchdown().has_value());
    worst_position = std::max(worst_position, (chip.state().head<2>() - rk4.state().head<2>()).cwiseAbs().maxCoeff());
    worst_alpha = std::max(worst_alpha, std::abs(chip.state()(gen::kAlpha) - rk4.state()(gen::kAlpha)));
  }
  EXPECT_NEAR(chip.time(), 10.0, 1e-9);
  EXPECT_LT(worst_position, 0.01);                           // [m]
  EXPECT_LT(worst_alpha, 0.5 * ChipmunkPlant::kStep * 1.0);  // [rad] kStep / 2 x 1 rad/s
  EXPECT_GT(worst_position, 0.0);  // two integrators, not one
  RecordProperty("worst_position_m", std::to_string(worst_position));
  RecordProperty("worst_alpha_rad", std::to_string(worst_alpha));
}

TEST(ChipmunkPlant, ContactIsJudgedAtTheVelocityBeforeItsImpulse) {
  const PlantConfig v = truth();
  ChipmunkPlant plant(v, 2.0);
  const double y0 = 10.0;
  plant.reset(0.0, state(400.0, y0, 0.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < 200 && !plant.touchdown(); ++k) plant.advance(Vec2(0.0, 0.0), kPeriod);
  ASSERT_TRUE(plant.touchdown().has_value());
  const TouchdownEvent& td = *plant.touchdown();
  const double t_star = std::sqrt(2.0 * y0 / v.gravity);
  // Explicit Euler under constant g: the velocity is exact at every step (v_n = -g n kStep) and the base
  // crosses y = 0 kStep / 2 late (y_n = y0 - g kStep^2 n (n - 1) / 2). The contact is found in the step whose
  // position update crossed; the time is that step's end, the velocity its start's: |t - t*| <= 1.5 kStep,
  // |vy + g t*| <= 0.5 g kStep. 3 kStep and 3 g kStep also hold a contact found a step late (2.5 kStep,
  // 1.5 g kStep).
  EXPECT_NEAR(td.t, t_star, 3 * ChipmunkPlant::kStep);
  EXPECT_NEAR(td.state(gen::kVy), -v.gravity * t_star, 3 * v.gravity * ChipmunkPlant::kStep);
  // The position is the one after that step: below the pad by at most one step's travel, g t* kStep = 1.4 mm
  // (alpha stays 0: no torque). Bound: two steps' travel, a contact found one step late included.
  EXPECT_LE(td.lowest_point, 0.0);
  EXPECT_GT(td.lowest_point, -2.0 * v.gravity * t_star * ChipmunkPlant::kStep);
  ASSERT_TRUE(td.upright.has_value());
  EXPECT_TRUE(*td.upright);  // dropped flat from 10 m, it stays on its base
  EXPECT_EQ(plant.time(), td.t);
  EXPECT_TRUE(plant.advance(Vec2(600.0, 0.0), kPeriod).touched_down);  // the plant has stopped
  EXPECT_EQ(plant.time(), td.t);
}

TEST(ChipmunkPlant, AnUprightTouchdownStandsAndATiltedOneFalls) {
  const PlantConfig v = truth();
  const double tip = std::atan2(v.width, v.length);  // [rad] 0.0997 for the reference body
  for (const double alpha : {0.0, 0.05, 0.2}) {
    ChipmunkPlant plant(v, 2.0);
    plant.reset(0.0, state(400.0, 0.3, alpha, 0.0, -0.5, 0.0));
    for (int k = 0; k < 200 && !plant.touchdown(); ++k) plant.advance(Vec2(0.0, 0.0), kPeriod);
    ASSERT_TRUE(plant.touchdown().has_value());
    ASSERT_TRUE(plant.touchdown()->upright.has_value());
    EXPECT_EQ(*plant.touchdown()->upright, alpha < tip) << "alpha " << alpha << ", max tilt after contact "
                                                         << plant.touchdown()->max_tilt_after;
  }
  // No roll-out asked for: the verdict is taken at contact.
  ChipmunkPlant at_once(v, 0.0);
  at_once.reset(0.0, state(400.0, 0.3, 0.2, 0.0, -0.5, 0.0));
  for (int k = 0; k < 200 && !at_once.touchdown(); ++k) at_once.advance(Vec2(0.0, 0.0), kPeriod);
  EXPECT_FALSE(*at_once.touchdown()->upright);  // 0.2 rad is past the tip-over angle already
}

TEST(ChipmunkPlant, InertiaIsTheModelsAndTorquesAreClockwise) {
  // A pure clockwise torque tau for 1 s: alpha = tau t^2 / (2 m L^2 / 12).
  const PlantConfig v = truth();
  DisturbanceConfig d;
  d.torque = 25.0;
  ChipmunkPlant plant(v, 2.0);
  plant.set_disturbance(std::make_shared<ScenarioDisturbance>(d));
  plant.reset(0.0, state(0.0, 500.0, 0.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < 50; ++k) plant.advance(Vec2(v.mass * v.gravity, 0.0), kPeriod);
  const double inertia = v.mass * v.length * v.length / 12.0;
  EXPECT_NEAR(plant.state()(gen::kAlpha), 0.5 * 25.0 / inertia, 1e-3 * 0.5 * 25.0 / inertia);
  // A positive nozzle angle turns the body counter-clockwise (alpha decreases), as in the model.
  ChipmunkPlant nozzle(v, 2.0);
  nozzle.reset(0.0, state(0.0, 500.0, 0.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < 10; ++k) nozzle.advance(Vec2(300.0, 0.1), kPeriod);
  EXPECT_LT(nozzle.state()(gen::kAlpha), 0.0);
  EXPECT_GT(nozzle.state()(gen::kX), 0.0);  // and pushes it towards +x at first (thrust along alpha + theta)
}

TEST(ChipmunkPlant, FuelBurnsAsOnTheRk4Plant) {
  PlantConfig v = truth();
  v.isp = 200.0;
  v.dry_mass = 20.0;
  ChipmunkPlant chip(v, 2.0);
  Rk4Plant rk4(v, 0.001);
  chip.reset(0.0, state(400.0, 500.0, 0.0, 0.0, 0.0, 0.0));
  rk4.reset(0.0, state(400.0, 500.0, 0.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < 250; ++k) {
    chip.advance(Vec2(500.0, 0.0), kPeriod);
    rk4.advance(Vec2(500.0, 0.0), kPeriod);
  }
  ASSERT_TRUE(chip.fuel_used().has_value());
  // The mass rate is constant at constant thrust, so both integrate the mass exactly: only the rounding of
  // 50000 additions to ~30 kg remains (<= 50000 x ulp(30) / 2 = 9e-11 kg).
  EXPECT_NEAR(*chip.fuel_used(), *rk4.fuel_used(), 1e-9);
  // Explicit Euler errs in height by kStep / 2 x |2 dv - a(0) t| for a smooth acceleration a(t): dv = 36.1 m/s,
  // a(0) = 500 / 30 - 9.81 = 6.86 m/s^2, t = 5 s: 1.9 mm. A plant that kept the wet mass (its thrust
  // acceleration 4 % low by the end) would be 3 m off: 1 cm tells the two apart with 5 x on either side.
  EXPECT_NEAR(chip.state()(gen::kY), rk4.state()(gen::kY), 0.01);
  EXPECT_FALSE(ChipmunkPlant(truth(), 2.0).fuel_used().has_value());
}

TEST(ChipmunkPlant, RejectsBadArguments) {
  PlantConfig rod = truth();
  rod.width = 0.0;
  EXPECT_THROW(ChipmunkPlant(rod, 2.0), std::invalid_argument);
  EXPECT_THROW(ChipmunkPlant(truth(), -1.0), std::invalid_argument);
  ChipmunkPlant plant(truth(), 2.0);
  plant.reset(0.0, state(0, 10, 0, 0, 0, 0));
  EXPECT_THROW(plant.advance(Vec2(std::nan(""), 0.0), kPeriod), std::invalid_argument);
  EXPECT_THROW(plant.advance(Vec2(0.0, 0.0), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rocket::sim
