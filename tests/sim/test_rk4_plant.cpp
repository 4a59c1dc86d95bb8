// Rk4Plant: touchdown detection against closed forms, step-size independence, zero-order hold and clamping,
// disturbance forces.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "firmware/model/vehicle_params.hpp"
#include "host_sim/plant/disturbance.hpp"
#include "host_sim/plant/rk4_plant.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {
namespace {

constexpr double kPeriod = 0.02;  // [s] control period used by the tests

VehicleConfig vehicle() { return reference_scenario().plant; }

Vec6 state(double x, double y, double alpha, double vx, double vy, double alpha_rate) {
  Vec6 s;
  s << x, y, alpha, vx, vy, alpha_rate;
  return s;
}

// Holds `u` tick after tick until touchdown (or max_ticks).
void run_until_touchdown(Plant& plant, const Vec2& u, int max_ticks = 100000) {
  for (int k = 0; k < max_ticks && !plant.touchdown(); ++k) {
    plant.advance(u, kPeriod);
  }
}

TEST(SimPlant, VerticalDropFromRestMatchesClosedForm) {
  const VehicleConfig v = vehicle();
  ASSERT_EQ(v.thrust_min, 0.0);
  for (const double y0 : {10.0, 1.234567, 600.0}) {
    Rk4Plant plant(v, 0.001);
    plant.reset(0.0, state(400.0, y0, 0.0, 0.0, 0.0, 0.0));
    run_until_touchdown(plant, Vec2(0.0, 0.0));
    ASSERT_TRUE(plant.touchdown().has_value());
    const TouchdownEvent& td = *plant.touchdown();
    const double t_star = std::sqrt(2.0 * y0 / v.gravity);
    const double vy_star = -v.gravity * t_star;
    EXPECT_NEAR(td.t, t_star, 1e-9 * t_star) << "y0 = " << y0;
    EXPECT_NEAR(td.state(gen::kVy), vy_star, 1e-9 * std::abs(vy_star));
    EXPECT_NEAR(td.state(gen::kY), 0.0, 1e-9 * y0);
    EXPECT_EQ(td.state(gen::kX), 400.0);
    EXPECT_NEAR(td.lowest_point, 0.0, 1e-9 * y0);
    EXPECT_EQ(plant.time(), td.t);
    EXPECT_LE(plant.min_lowest_point_height(), 1e-9 * y0);
  }
}

TEST(SimPlant, TiltedBodyTouchesWithTheLowerCorner) {
  const VehicleConfig v = vehicle();
  const double y0 = 5.0;
  for (const double alpha : {0.1, -0.1, 0.3, 1.0}) {
    // Analytic lowest point of the body: y + (L/2)(1 - cos a) - (w/2)|sin a|.
    const double offset = 0.5 * v.length * (1.0 - std::cos(alpha)) - 0.5 * v.width * std::abs(std::sin(alpha));
    ASSERT_NEAR(model::lowest_point_height(state(0, y0, alpha, 0, 0, 0), v), y0 + offset, 1e-15);
    Rk4Plant plant(v, 0.001);
    plant.reset(0.0, state(0.0, y0, alpha, 0.0, 0.0, 0.0));
    run_until_touchdown(plant, Vec2(0.0, 0.0));
    ASSERT_TRUE(plant.touchdown().has_value());
    const TouchdownEvent& td = *plant.touchdown();
    const double t_star = std::sqrt(2.0 * (y0 + offset) / v.gravity);
    EXPECT_NEAR(td.t, t_star, 1e-9 * t_star) << "alpha = " << alpha;
    EXPECT_NEAR(td.state(gen::kY), -offset, 1e-9);  // centre of mass height when the corner touches
    EXPECT_EQ(td.state(gen::kAlpha), alpha);
    if (std::abs(alpha) < 0.2) {
      // Small tilt: the corner is below the upright base, so contact comes before y = 0.
      EXPECT_GT(td.state(gen::kY), 0.0);
      EXPECT_LT(td.t, std::sqrt(2.0 * y0 / v.gravity));
    }
  }
}

TEST(SimPlant, ContactTimeIndependentOfFineStep) {
  const VehicleConfig v = vehicle();
  double t_ref = 0.0;
  for (const double step : {0.002, 0.001, 0.0007, 0.0001}) {
    Rk4Plant plant(v, step);
    plant.reset(0.0, state(0.0, 3.0, 0.05, 0.0, -1.0, 0.0));
    run_until_touchdown(plant, Vec2(0.0, 0.0));
    ASSERT_TRUE(plant.touchdown());
    if (t_ref == 0.0) {
      t_ref = plant.touchdown()->t;
    }
    // Constant acceleration: RK4 is exact, so only the root-find tolerance remains.
    EXPECT_NEAR(plant.touchdown()->t, t_ref, 1e-11) << "step " << step;
  }
}

// A manoeuvre with thrust, nozzle and rotation over 3 s, returning the final state.
Vec6 manoeuvre(double step) {
  Rk4Plant plant(vehicle(), step);
  plant.reset(0.0, state(100.0, 600.0, 1.04, 3.0, -5.0, 0.1));
  for (int k = 0; k < 150; ++k) {
    const double t = k * kPeriod;
    plant.advance(Vec2(350.0 + 100.0 * std::sin(t), 0.2 * std::cos(2.0 * t)), kPeriod);
  }
  EXPECT_FALSE(plant.touchdown());
  return plant.state();
}

TEST(SimPlant, StepSizeIndependenceToRk4Accuracy) {
  // 1 ms and 0.5 ms agree to RK4 accuracy (the difference is at the rounding level of ~600 m positions).
  const double d_fine = (manoeuvre(0.001) - manoeuvre(0.0005)).cwiseAbs().maxCoeff();
  EXPECT_LT(d_fine, 1e-9) << "d(1ms, 0.5ms) = " << d_fine;
  // The integrator is fourth order: with steps large enough to be above rounding, halving the step divides
  // the difference by 16. At 20 ms the next term of the error expansion still moves the ratio by several
  // percent (it is O(h) relative), so the window is order 4 -+ 0.2 (log2 14 = 3.81, log2 18 = 4.17), which
  // orders 3 and 5 (ratios 8 and 32) miss by far.
  const double d_coarse = (manoeuvre(0.02) - manoeuvre(0.01)).cwiseAbs().maxCoeff();
  const double d_mid = (manoeuvre(0.01) - manoeuvre(0.005)).cwiseAbs().maxCoeff();
  const double ratio = d_coarse / d_mid;
  EXPECT_GT(ratio, 14.0) << "d(20ms,10ms) = " << d_coarse << ", d(10ms,5ms) = " << d_mid;
  EXPECT_LT(ratio, 18.0) << "d(20ms,10ms) = " << d_coarse << ", d(10ms,5ms) = " << d_mid;
}

TEST(SimPlant, ZeroOrderHoldOverOnePeriod) {
  Rk4Plant plant(vehicle(), 0.001);
  const Vec6 s0 = state(10.0, 50.0, 0.2, 1.0, -2.0, 0.05);
  plant.reset(1.0, s0);
  const Vec2 u(400.0, -0.1);
  plant.advance(u, kPeriod);
  // Same as 20 explicit RK4 steps of 1 ms with u held.
  Rk4Plant::Point s{s0, vehicle().mass};
  for (int k = 0; k < 20; ++k) {
    s = plant.rk4_step(1.0 + k * (kPeriod / 20), s, u, kPeriod / 20);
  }
  EXPECT_EQ(plant.state(), s.s);
  EXPECT_DOUBLE_EQ(plant.time(), 1.0 + kPeriod);
  // A period that is not a multiple of the step uses equal shorter steps.
  Rk4Plant odd(vehicle(), 0.001);
  odd.reset(0.0, s0);
  odd.advance(u, 0.0105);  // 11 steps of 0.0105 / 11 s
  Rk4Plant::Point q{s0, vehicle().mass};
  for (int k = 0; k < 11; ++k) {
    q = odd.rk4_step(k * (0.0105 / 11), q, u, 0.0105 / 11);
  }
  EXPECT_EQ(odd.state(), q.s);
}

TEST(SimPlant, CommandsAreClampedAndCounted) {
  const VehicleConfig v = vehicle();
  Rk4Plant plant(v, 0.001);
  plant.reset(0.0, state(0.0, 500.0, 0.0, 0.0, 0.0, 0.0));

  PlantAdvance a = plant.advance(Vec2(300.0, 0.1), kPeriod);
  EXPECT_FALSE(a.clamped);
  EXPECT_EQ(a.applied, Vec2(300.0, 0.1));

  a = plant.advance(Vec2(1000.0, 0.0), kPeriod);
  EXPECT_TRUE(a.clamped);
  EXPECT_EQ(a.applied, Vec2(v.thrust_max, 0.0));

  a = plant.advance(Vec2(-5.0, -1.0), kPeriod);
  EXPECT_TRUE(a.clamped);
  EXPECT_EQ(a.applied, Vec2(v.thrust_min, -v.nozzle_max));

  a = plant.advance(Vec2(v.thrust_max, v.nozzle_max), kPeriod);  // exactly at the limits: not clamped
  EXPECT_FALSE(a.clamped);

  const ActuatorClampStats& c = plant.clamp_stats();
  EXPECT_EQ(c.commands, 4);
  EXPECT_EQ(c.clamped, 2);
  EXPECT_EQ(c.thrust_high, 1);
  EXPECT_EQ(c.thrust_low, 1);
  EXPECT_EQ(c.nozzle_limit, 1);

  // The clamped command is what was integrated.
  Rk4Plant a_plant(v, 0.001);
  Rk4Plant b_plant(v, 0.001);
  a_plant.reset(0.0, state(0.0, 500.0, 0.3, 0.0, 0.0, 0.0));
  b_plant.reset(0.0, state(0.0, 500.0, 0.3, 0.0, 0.0, 0.0));
  a_plant.advance(Vec2(5000.0, 3.0), kPeriod);
  b_plant.advance(Vec2(v.thrust_max, v.nozzle_max), kPeriod);
  EXPECT_EQ(a_plant.state(), b_plant.state());
}

TEST(SimPlant, StopsAtTouchdown) {
  Rk4Plant plant(vehicle(), 0.001);
  plant.reset(0.0, state(0.0, 0.5, 0.0, 0.0, 0.0, 0.0));
  run_until_touchdown(plant, Vec2(0.0, 0.0));
  ASSERT_TRUE(plant.touchdown());
  const Vec6 frozen = plant.state();
  const double t = plant.time();
  const std::int64_t commands = plant.clamp_stats().commands;
  const PlantAdvance a = plant.advance(Vec2(600.0, 0.0), kPeriod);
  EXPECT_TRUE(a.touched_down);
  EXPECT_EQ(plant.state(), frozen);
  EXPECT_EQ(plant.time(), t);
  EXPECT_EQ(plant.clamp_stats().commands, commands);
}

TEST(SimPlant, StartInContactIsImmediateTouchdown) {
  Rk4Plant plant(vehicle(), 0.001);
  plant.reset(2.0, state(0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  ASSERT_TRUE(plant.touchdown());
  EXPECT_EQ(plant.touchdown()->t, 2.0);
  plant.reset(0.0, state(0.0, 1.0, 0.0, 0.0, 0.0, 0.0));  // reset clears it
  EXPECT_FALSE(plant.touchdown());
}

TEST(SimPlant, ThrustDrivesThePlantThroughTheGeneratedModel) {
  // Hover: F = m g upright keeps the state (to rounding).
  const VehicleConfig v = vehicle();
  Rk4Plant plant(v, 0.001);
  plant.reset(0.0, state(5.0, 100.0, 0.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < 50; ++k) {
    plant.advance(Vec2(v.mass * v.gravity, 0.0), kPeriod);
  }
  EXPECT_NEAR(plant.state()(gen::kY), 100.0, 1e-9);
  EXPECT_NEAR(plant.state()(gen::kVy), 0.0, 1e-9);
  // A positive nozzle angle gives a negative angular acceleration: -(r/I) F sin(theta).
  const Vec6 f = plant.derivative(0.0, {state(0, 100, 0, 0, 0, 0), v.mass}, Vec2(300.0, 0.2)).s;
  const double r = 0.5 * v.length;
  const double inertia = v.mass * v.length * v.length / 12.0;
  EXPECT_NEAR(f(gen::kAlphaRate), -(r / inertia) * 300.0 * std::sin(0.2), 1e-12);
}

PlantConfig burning(double isp, double dry_mass) {
  PlantConfig p;
  static_cast<VehicleConfig&>(p) = vehicle();
  p.isp = isp;
  p.dry_mass = dry_mass;
  return p;
}

TEST(SimPlant, FuelBurnFollowsTheRocketEquation) {
  // Upright, constant thrust F: m(t) = m0 - F t / (isp g0) and vy(t) = isp g0 ln(m0 / m(t)) - g t.
  const PlantConfig p = burning(200.0, 20.0);
  const double F = 500.0;
  const double ve = p.isp * Rk4Plant::kStandardGravity;  // [m/s] exhaust velocity
  Rk4Plant plant(p, 0.001);
  plant.reset(0.0, state(400.0, 500.0, 0.0, 0.0, 0.0, 0.0));
  double impulse = 0.0;
  for (int k = 0; k < 250; ++k) {
    impulse += plant.advance(Vec2(F, 0.0), kPeriod).impulse;
  }
  const double t = 250 * kPeriod;
  const double m = p.mass - F * t / ve;
  EXPECT_NEAR(plant.mass(), m, 1e-12 * p.mass);
  ASSERT_TRUE(plant.fuel_used().has_value());
  EXPECT_NEAR(*plant.fuel_used(), F * t / ve, 1e-12 * p.mass);
  EXPECT_NEAR(impulse, F * t, 1e-9 * F * t);
  EXPECT_NEAR(plant.state()(gen::kVy), ve * std::log(p.mass / m) - p.gravity * t, 1e-9);
  // The same thrust on a plant that burns nothing: constant mass, no fuel_used.
  Rk4Plant fixed(vehicle(), 0.001);
  fixed.reset(0.0, state(400.0, 500.0, 0.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < 250; ++k) {
    fixed.advance(Vec2(F, 0.0), kPeriod);
  }
  EXPECT_EQ(fixed.mass(), vehicle().mass);
  EXPECT_FALSE(fixed.fuel_used().has_value());
  EXPECT_NEAR(fixed.state()(gen::kVy), (F / vehicle().mass - vehicle().gravity) * t, 1e-9);
}

TEST(SimPlant, EngineGivesNoThrustAtTheDryMassAndTheInertiaFollowsTheMass) {
  // isp 5 s, 1 kg of propellant at 600 N: burnt out after 1 * 5 * g0 / 600 = 0.0817 s, then free fall.
  const PlantConfig p = burning(5.0, vehicle().mass - 1.0);
  const double F = 600.0;
  const double t_burn = 1.0 * p.isp * Rk4Plant::kStandardGravity / F;
  Rk4Plant plant(p, 0.001);
  plant.reset(0.0, state(400.0, 500.0, 0.0, 0.0, 0.0, 0.0));
  double impulse = 0.0;
  for (int k = 0; k < 50; ++k) {
    impulse += plant.advance(Vec2(F, 0.0), kPeriod).impulse;
  }
  EXPECT_EQ(plant.mass(), p.dry_mass);
  EXPECT_EQ(*plant.fuel_used(), 1.0);
  EXPECT_NEAR(impulse, F * t_burn, F * 0.001);  // within one fine step of burn
  EXPECT_EQ(plant.engine_thrust(F, p.dry_mass), 0.0);
  const Rk4Plant::Point dry = plant.derivative(0.0, {plant.state(), plant.mass()}, Vec2(F, 0.2));
  EXPECT_EQ(dry.m, 0.0);
  EXPECT_EQ(dry.s(gen::kVy), -p.gravity);  // no thrust left
  EXPECT_EQ(dry.s(gen::kAlphaRate), 0.0);
  // With propellant, the angular acceleration is that of the current mass: I = m L^2 / 12.
  const double m = 25.0;
  const Rk4Plant::Point wet = Rk4Plant(burning(200.0, 20.0), 0.001).derivative(0.0, {state(0, 100, 0, 0, 0, 0), m},
                                                                              Vec2(300.0, 0.2));
  EXPECT_NEAR(wet.s(gen::kAlphaRate), -(0.5 * p.length / (m * p.length * p.length / 12.0)) * 300.0 * std::sin(0.2),
              1e-12);
  EXPECT_NEAR(wet.m, -300.0 / (200.0 * Rk4Plant::kStandardGravity), 1e-15);
}

TEST(SimPlant, DisturbanceForcesAndTorque) {
  const VehicleConfig v = vehicle();
  DisturbanceConfig d;
  d.wind_force = Vec2(6.0, 0.0);
  d.torque = 25.0;
  Rk4Plant plant(v, 0.001);
  plant.set_disturbance(std::make_shared<ScenarioDisturbance>(d));
  plant.reset(0.0, state(0.0, 100.0, 0.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < 50; ++k) {
    plant.advance(Vec2(0.0, 0.0), kPeriod);
  }
  const double t = 1.0;
  const double inertia = v.mass * v.length * v.length / 12.0;
  EXPECT_NEAR(plant.state()(gen::kX), 0.5 * (6.0 / v.mass) * t * t, 1e-12);
  EXPECT_NEAR(plant.state()(gen::kAlpha), 0.5 * (25.0 / inertia) * t * t, 1e-12);
  EXPECT_NEAR(plant.state()(gen::kY), 100.0 - 0.5 * v.gravity * t * t, 1e-9);

  // Gust: 1-cos shape, zero outside [start, start + duration], peak in the middle.
  DisturbanceConfig g;
  g.gust_force = Vec2(0.0, 10.0);
  g.gust_start = 1.0;
  g.gust_duration = 2.0;
  const ScenarioDisturbance gust(g);
  EXPECT_EQ(gust.wrench(0.5, Vec6::Zero()).fy, 0.0);
  EXPECT_NEAR(gust.wrench(2.0, Vec6::Zero()).fy, 10.0, 1e-12);
  EXPECT_NEAR(gust.wrench(1.5, Vec6::Zero()).fy, 5.0, 1e-12);
  EXPECT_EQ(gust.wrench(3.5, Vec6::Zero()).fy, 0.0);
  EXPECT_TRUE(has_forces(g));
  EXPECT_FALSE(has_forces(DisturbanceConfig{}));
}

TEST(SimPlant, RejectsBadArguments) {
  EXPECT_THROW(Rk4Plant(vehicle(), 0.0), std::invalid_argument);
  VehicleConfig bad = vehicle();
  bad.mass = -1.0;
  EXPECT_THROW(Rk4Plant(bad, 0.001), std::invalid_argument);
  EXPECT_THROW(Rk4Plant(burning(200.0, 0.0), 0.001), std::invalid_argument);
  EXPECT_THROW(Rk4Plant(burning(200.0, vehicle().mass), 0.001), std::invalid_argument);
  EXPECT_THROW(Rk4Plant(burning(0.0, 20.0), 0.001), std::invalid_argument);
  Rk4Plant plant(vehicle(), 0.001);
  plant.reset(0.0, state(0, 10, 0, 0, 0, 0));
  EXPECT_THROW(plant.advance(Vec2(std::nan(""), 0.0), kPeriod), std::invalid_argument);
  EXPECT_THROW(plant.advance(Vec2(0.0, 0.0), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rocket::sim
