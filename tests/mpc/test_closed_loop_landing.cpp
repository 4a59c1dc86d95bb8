// Closed loop: the firmware controller (through its host adapter) against the RK4 plant, reference scenario.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/controllers/registry.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim {
namespace {

SimulationResult fly(const std::string& controller_name, const Scenario& scenario) {
  auto controller = make_controller(controller_name, scenario);
  auto plant = make_plant("rk4", scenario);
  return simulate(scenario, *controller, *plant);
}

void expect_clean_landing(const SimulationResult& r, const Scenario& s) {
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
  for (const TickRecord& tick : r.log) {
    ASSERT_TRUE(tick.command.allFinite());
    EXPECT_GE(tick.command[0], s.vehicle.thrust_min);
    EXPECT_LE(tick.command[0], s.vehicle.thrust_max);
    EXPECT_LE(std::fabs(tick.command[1]), s.vehicle.nozzle_max);
    EXPECT_GT(tick.lowest_point, -1e-9);  // never below ground before touchdown
  }
}

TEST(ClosedLoopLanding, ReferenceScenarioRtiDouble) {
  const Scenario s = reference_scenario();
  expect_clean_landing(fly("rti", s), s);
}

TEST(ClosedLoopLanding, ReferenceScenarioRtiFloat) {
  const Scenario s = reference_scenario();
  expect_clean_landing(fly("rti-f32", s), s);
}

}  // namespace
}  // namespace rocket::sim
