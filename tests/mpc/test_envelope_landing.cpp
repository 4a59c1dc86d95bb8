// Closed loop from a spread of start states across the landing envelope of the external contract
// (docs/cli.md, "The landing envelope"): corners, the centre and fixed-seed random points. Every one must
// land inside the default tolerances by 35 s with the RTI controller against the RK4 plant, and against the
// rigid-body (Chipmunk2D) plant, where it must also stay upright after contact. The reference landing flies on
// each plant, and with fuel burn, and in the real world of the dispersed flights. (The controller here is the
// unsanitized instance: CMake links it in.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "host_sim/controllers/registry.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/landing_envelope.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/simulator.hpp"
#include "tests/support/envelope_starts.hpp"

namespace rocket::sim {
namespace {


using test::envelope_starts;
using test::Lcg;
using Start = test::EnvelopeStart;

// The start random_2 (it first drifts away from the pad, tilted, then descends from ~750 m) perturbed by
// round-off: every component scaled by (1 + e), |e| <= 1e-12. Without the formulation's thrust floor
// the plan coasted at zero thrust there, spinning freely into a fall at ~78 m/s that it could only
// just brake, and which of these starts landed depended on the last bits of the arithmetic: of the
// first 32 perturbations of this sequence, numbers 20 and 26 crashed (vy = -34 and -12 m/s at
// touchdown, Release build) and the other 30 landed. The test flies numbers 20 to 27.
std::vector<Start> roundoff_starts() {
  const Start base = envelope_starts()[9];  // random_2
  std::vector<Start> v;
  Lcg rng(7);
  for (int i = 0; i < 28; ++i) {
    Vec6 s = base.state;
    for (int j = 0; j < 6; ++j) s[j] *= 1.0 + (rng.uniform() - 0.5) * 2e-12;
    if (i >= 20) v.push_back({base.name + "_roundoff_" + std::to_string(i), s});
  }
  return v;
}

struct Flight {
  Start start;
  std::string plant;
};

std::vector<Flight> on(const std::vector<Start>& starts, const std::string& plant) {
  std::vector<Flight> v;
  for (const Start& s : starts) v.push_back({s, plant});
  return v;
}

std::string flight_name(const ::testing::TestParamInfo<Flight>& f) { return f.param.start.name; }

SimulationResult fly(const Scenario& s, const std::string& plant_name) {
  auto controller = make_controller("rti", s);
  auto plant = make_plant(plant_name, s);
  return simulate(s, *controller, *plant);
}

// Landed inside the scenario's tolerances, every command finite and in bounds, never below the ground; on the
// rigid-body plant also upright after contact.
void expect_landed(const SimulationResult& r, const Scenario& s, const std::string& plant_name) {
  const SimulationReport& rep = r.report;
  EXPECT_EQ(rep.outcome, Outcome::kLanded) << rep.outcome_detail;
  ASSERT_TRUE(rep.touchdown.has_value());
  EXPECT_LE(std::fabs(rep.touchdown->x - s.target.x), s.touchdown.x_err);
  EXPECT_LE(std::fabs(rep.touchdown->vx), s.touchdown.vx);
  EXPECT_LE(std::fabs(rep.touchdown->vy), s.touchdown.vy);
  EXPECT_LE(std::fabs(rep.touchdown->alpha), s.touchdown.alpha);
  EXPECT_LE(std::fabs(rep.touchdown->alpha_rate), s.touchdown.alpha_rate);
  EXPECT_LE(rep.touchdown->t, s.touchdown.t_max);
  EXPECT_EQ(rep.nonfinite_commands, 0);
  EXPECT_EQ(rep.command_bounds_violated, 0);
  for (const TickRecord& tick : r.log) EXPECT_GT(tick.lowest_point, -1e-9) << "below ground at t = " << tick.t;
  if (plant_name == "chipmunk") {
    ASSERT_TRUE(rep.upright_after_contact.has_value());
    EXPECT_TRUE(*rep.upright_after_contact);
  }
}

class EnvelopeLanding : public ::testing::TestWithParam<Flight> {};

TEST_P(EnvelopeLanding, RtiLandsInsideTolerancesBy35s) {
  Scenario s = reference_scenario();
  s.name = GetParam().start.name;
  s.initial.state = GetParam().start.state;
  s.touchdown.t_max = kEnvelopeTouchdownBy;
  s.simulation.t_max = kEnvelopeTouchdownBy;
  expect_landed(fly(s, GetParam().plant), s, GetParam().plant);
}

TEST(PlantLanding, ReferenceScenarioOnTheRigidBodyPlant) {
  const Scenario s = reference_scenario();
  expect_landed(fly(s, "chipmunk"), s, "chipmunk");
}

TEST(PlantLanding, ReferenceScenarioWithFuelBurn) {
  // Isp 200 s, dry mass 20 kg: the controller's model keeps the wet 30 kg.
  Scenario s = reference_scenario();
  s.plant.isp = 200.0;
  s.plant.dry_mass = 20.0;
  validate(s);
  for (const char* plant : {"rk4", "chipmunk"}) {
    const SimulationResult r = fly(s, plant);
    expect_landed(r, s, plant);
    ASSERT_TRUE(r.report.fuel_used.has_value());
    // Every kilogram burnt is thrust impulse / (isp g0), to the plants' one-step flame-out rounding.
    EXPECT_NEAR(*r.report.fuel_used, r.report.thrust_impulse / (200.0 * 9.80665), 1e-9) << plant;
    EXPECT_GT(*r.report.fuel_used, 3.0) << plant;
  }
  Scenario no_burn = reference_scenario();
  no_burn.simulation.t_max = 1.0;
  EXPECT_FALSE(fly(no_burn, "rk4").report.fuel_used.has_value());
}

// The reference start in the real world of docs/robustness.md's dispersed flights, each condition alone and
// then all at once on the rigid-body plant: the navigation filter and the offset-free model land it within
// the dispersed tolerances; without the filter the noise and the wind leave it hovering until the time runs
// out (the measurements), which the test checks too, so that it cannot pass for the wrong reason.
Scenario dispersed_reference() {
  Scenario s = reference_scenario();
  s.touchdown.t_max = 40.0;
  s.simulation.t_max = 40.0;
  s.touchdown.x_err = 1.0;
  s.touchdown.vx = 0.2;
  s.touchdown.vy = 1.0;
  s.touchdown.alpha = 0.05;
  s.touchdown.alpha_rate = 0.1;
  return s;
}
void add_noise(Scenario& s) {
  s.disturbance.noise_std << 0.5, 0.5, 0.005, 0.05, 0.05, 0.005;
  s.disturbance.seed = 3;
}
void add_wind(Scenario& s) {  // 10 N steady from the left, a 1-cos gust to 25 N at 15-18 s
  s.disturbance.drag_area_normal = 0.1;
  s.disturbance.drag_area_axial = 0.01;
  s.disturbance.cp_offset = 0.5;
  s.disturbance.wind_speed = Vec2(12.8, 0.0);
  s.disturbance.gust_speed = Vec2(7.4, 0.0);
  s.disturbance.gust_start = 15.0;
  s.disturbance.gust_duration = 3.0;
}
void add_mass_and_fuel(Scenario& s) {  // 10 % heavier than the model, burning down towards 20 kg dry
  s.plant.mass = 33.0;
  s.plant.isp = 200.0;
  s.plant.dry_mass = 20.0;
  s.estimator.isp = 200.0;
}

TEST(RealWorldLanding, SensorNoise) {
  Scenario s = dispersed_reference();
  add_noise(s);
  validate(s);
  const SimulationResult r = fly(s, "rk4");
  expect_landed(r, s, "rk4");
  ASSERT_TRUE(r.report.estimator.has_value());
  s.estimator.enabled = false;
  EXPECT_EQ(fly(s, "rk4").report.outcome, Outcome::kTimeout);
}

TEST(RealWorldLanding, SideWindAndGust) {
  Scenario s = dispersed_reference();
  add_wind(s);
  validate(s);
  const SimulationResult r = fly(s, "rk4");
  expect_landed(r, s, "rk4");
  // The estimate leans against the wind: d_x > 0 for a wind towards +x.
  EXPECT_GT(r.report.estimator->disturbance[0], 0.1);
  s.estimator.enabled = false;
  EXPECT_EQ(fly(s, "rk4").report.outcome, Outcome::kTimeout);
}

TEST(RealWorldLanding, HeavierPlantBurningFuel) {
  Scenario s = dispersed_reference();
  add_mass_and_fuel(s);
  validate(s);
  const SimulationResult r = fly(s, "rk4");
  expect_landed(r, s, "rk4");
  EXPECT_LT(std::fabs(r.report.estimator->mass - r.report.estimator->plant_mass), 0.1 * s.vehicle.mass);
}

TEST(RealWorldLanding, AllAtOnceOnTheRigidBodyPlant) {
  Scenario s = dispersed_reference();
  add_noise(s);
  add_wind(s);
  add_mass_and_fuel(s);
  s.disturbance.thrust_scale = 0.95;
  s.disturbance.nozzle_bias = 0.01;
  s.disturbance.delay_ticks = 1;
  validate(s);
  expect_landed(fly(s, "chipmunk"), s, "chipmunk");
}

INSTANTIATE_TEST_SUITE_P(Envelope, EnvelopeLanding, ::testing::ValuesIn(on(envelope_starts(), "rk4")), flight_name);
INSTANTIATE_TEST_SUITE_P(RoundOff, EnvelopeLanding, ::testing::ValuesIn(on(roundoff_starts(), "rk4")), flight_name);
INSTANTIATE_TEST_SUITE_P(Chipmunk, EnvelopeLanding, ::testing::ValuesIn(on(envelope_starts(), "chipmunk")),
                         flight_name);

}  // namespace
}  // namespace rocket::sim
