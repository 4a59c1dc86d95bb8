// Wind and drag (host_sim/plant/aerodynamics.hpp): the steady side load and its torque, drag on the body's own
// motion, the gust and the seeded turbulence, and the scenario rule that wind needs a drag area.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/aerodynamics.hpp"
#include "host_sim/plant/disturbance.hpp"
#include "host_sim/scenario/scenario_error.hpp"
#include "host_sim/scenario/scenario_loader.hpp"

namespace rocket::sim {
namespace {

Vec6 upright_at_rest() { return Vec6::Zero(); }

TEST(Aerodynamics, SteadySideWindPushesAndTurnsTheBody) {
  DisturbanceConfig d;
  d.wind_speed = Vec2(12.0, 0.0);
  d.drag_area_normal = 0.1;
  d.cp_offset = 2.0;  // above the centre of mass
  const Aerodynamics aero(d);
  const Wrench w = aero.wrench(0.0, upright_at_rest());
  const double load = 0.5 * 1.225 * 0.1 * 12.0 * 12.0;  // [N] 8.82
  EXPECT_NEAR(w.fx, load, 1e-12);
  EXPECT_NEAR(w.fy, 0.0, 1e-12);
  EXPECT_NEAR(w.torque, 2.0 * load, 1e-12);  // the nose pushed towards +x: clockwise
  // Moving with the wind: no load.
  Vec6 drifting = upright_at_rest();
  drifting(gen::kVx) = 12.0;
  EXPECT_NEAR(aero.wrench(0.0, drifting).fx, 0.0, 1e-12);
}

TEST(Aerodynamics, DragOpposesTheBodysOwnMotion) {
  DisturbanceConfig d;
  d.drag_area_axial = 0.05;
  d.drag_area_normal = 0.1;
  const Aerodynamics aero(d);
  Vec6 falling = upright_at_rest();
  falling(gen::kVy) = -40.0;
  const Wrench w = aero.wrench(0.0, falling);
  EXPECT_NEAR(w.fy, 0.5 * 1.225 * 0.05 * 1600.0, 1e-9);  // axial drag, upwards
  EXPECT_NEAR(w.fx, 0.0, 1e-12);
  // Tilted by 90 degrees the same fall is across the body: the normal drag area acts.
  falling(gen::kAlpha) = 1.5707963267948966;
  EXPECT_NEAR(aero.wrench(0.0, falling).fy, 0.5 * 1.225 * 0.1 * 1600.0, 1e-9);
  EXPECT_TRUE(has_aerodynamics(d));
  EXPECT_FALSE(has_aerodynamics(DisturbanceConfig{}));
  EXPECT_TRUE(has_forces(d));
  // Through the scenario's disturbance, added to the force keys.
  d.wind_force = Vec2(3.0, 0.0);
  EXPECT_NEAR(ScenarioDisturbance(d).wrench(0.0, falling).fx, 3.0 + aero.wrench(0.0, falling).fx, 1e-12);
}

TEST(Aerodynamics, GustAndSeededTurbulence) {
  DisturbanceConfig d;
  d.drag_area_normal = 0.1;
  d.gust_speed = Vec2(6.0, 0.0);
  d.gust_start = 2.0;
  d.gust_duration = 4.0;
  EXPECT_NEAR(Aerodynamics(d).air_velocity(4.0)(0), 6.0, 1e-12);
  EXPECT_EQ(Aerodynamics(d).air_velocity(1.0)(0), 0.0);
  d.gust_speed.setZero();
  d.turbulence_std = 2.0;
  d.turbulence_time = 1.0;
  d.seed = 5;
  const Aerodynamics a(d);
  EXPECT_EQ(a.air_velocity(3.21), Aerodynamics(d).air_velocity(3.21));  // seeded: the same field every time
  d.seed = 6;
  EXPECT_NE(a.air_velocity(3.21), Aerodynamics(d).air_velocity(3.21));
  // Statistics over 500 s: standard deviation 2 m/s and correlation e^-1 after the correlation time.
  double sum = 0, sum2 = 0, lag = 0;
  int n = 0;
  for (double t = 0.0; t < 500.0; t += 0.05, ++n) {
    const double u = a.air_velocity(t)(0);
    sum += u;
    sum2 += u * u;
    lag += u * a.air_velocity(t + 1.0)(0);
  }
  const double var = sum2 / n - (sum / n) * (sum / n);
  // Standard errors over T = 500 s of a process of correlation exp(-|s| / tau), tau = 1 s: the sample standard
  // deviation sigma sqrt(tau / (2 T)) = 0.063 m/s; the lag-tau autocorrelation sqrt(0.594 tau / T) = 0.034
  // (Bartlett's formula, its integral for this correlation: 0.594 tau). The bounds are 4.7 and 4.3 of them
  // (a Monte Carlo of 400 such runs outside the project: 0.063 and 0.035). Sampled every 0.05 s, 20 samples
  // per correlation time, the continuous formulas hold; the samples fall on draws (every fifth), where the
  // interpolation changes nothing.
  EXPECT_NEAR(std::sqrt(var), 2.0, 0.3);
  EXPECT_NEAR(lag / n / var, std::exp(-1.0), 0.15);
  // Continuous in t (interpolated between draws): a draw's increment has a standard deviation of
  // sigma sqrt(1 - phi^2) = 0.28 m/s (phi = exp(-kTurbulenceStep / tau)), so a 5-sigma slope is 1.4 m/s per
  // 0.01 s: 1.4e-7 m/s over 1e-9 s. 1e-6 holds that with 7 x.
  EXPECT_NEAR(a.air_velocity(10.0 + 1e-9)(1), a.air_velocity(10.0)(1), 1e-6);
}

TEST(Aerodynamics, WindWithoutADragAreaIsAnError) {
  try {
    (void)parse_scenario("[disturbance]\nwind_speed = [10.0, 0.0]\n", "scen.toml");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "disturbance.wind_speed");
    EXPECT_NE(std::string(e.what()).find("no effect without"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parse_scenario("[disturbance]\nwind_speed = [10.0, 0.0]\ndrag_area_normal = 0.1\n", "scen.toml"));
}

}  // namespace
}  // namespace rocket::sim
