// Closed loop: the firmware controller (through its host adapter, under the sanitizers) against the RK4 plant,
// reference scenario; and through every fault class of a scenario's [faults] section (docs/faults.md). The
// landings on other plants fly in test_envelope_landing.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "firmware/app/controller_settings.hpp"
#include "host_sim/controllers/registry.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/fault_schedule.hpp"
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

// Statuses of the ticks at t in [t0, t1) [s].
std::set<std::string> statuses(const SimulationResult& r, double t0, double t1) {
  std::set<std::string> out;
  for (const TickRecord& tick : r.log) {
    if (tick.t + 1e-9 >= t0 && tick.t + 1e-9 < t1) out.insert(tick.status);
  }
  return out;
}

bool own_solve(const std::set<std::string>& s) {
  for (const std::string& status : s) {
    if (status != "solved" && status != "suboptimal") return false;
  }
  return !s.empty();
}

TEST(ClosedLoopLanding, ReferenceScenarioThroughEveryFaultClass) {
  Scenario s = reference_scenario();
  FaultsConfig& f = s.faults;
  f.measurement_nan = Vec2(3.0, 3.3);
  f.measurement_inf = Vec2(4.0, 4.1);
  f.component = 4;
  f.measurement_frozen = Vec2(5.0, 5.5);
  f.measurement_missing = Vec2(7.0, 7.4);
  f.measurement_outlier = Vec2(9.0, 9.2);
  f.outlier_offset << 0.0, 40.0, 0.0, 0.0, 0.0, 0.0;
  f.qp_failure = Vec2(11.0, 11.3);  // 15 ticks: 5 on the previous plan, then the safe law
  f.qp_iteration_cap = Vec2(13.0, 13.5);
  f.qp_nonfinite = Vec2(15.0, 15.06);
  f.overrun = Vec2(17.0, 17.2);
  f.overrun_delay = 0.05;
  f.clock_jump_time = 19.0;
  f.clock_jump = -2.0;
  validate(s);
  const SimulationResult r = fly("rti", s);
  expect_clean_landing(r, s);
  const double tick = 1.0 / s.simulation.rate_hz;
  const std::set<std::string> rejected{"invalid_measurement"};
  EXPECT_EQ(statuses(r, 3.0, 3.3), rejected);
  EXPECT_EQ(statuses(r, 4.0, 4.1), rejected);
  EXPECT_EQ(statuses(r, 5.0 + tick, 5.5), rejected);  // the window's first reading is new, its repeats are not
  EXPECT_EQ(statuses(r, 7.0, 7.4), rejected);
  EXPECT_EQ(statuses(r, 9.0, 9.2), rejected);
  // A QP fault hits the preparation of its tick, so its status shows from the next tick on. A failed
  // preparation leaves nothing prepared: the first tick after the window solves at its measurement.
  EXPECT_EQ(statuses(r, 11.0 + tick, 11.0 + 6 * tick), std::set<std::string>{"previous_plan"});
  EXPECT_EQ(statuses(r, 11.0 + 6 * tick, 11.3 + tick), std::set<std::string>{"safe_law"});
  EXPECT_EQ(statuses(r, 13.0 + tick, 13.5 + tick), std::set<std::string>{"suboptimal"});
  EXPECT_EQ(statuses(r, 15.0 + tick, 15.06), std::set<std::string>{"previous_plan"});
  // Recovery: the first tick after each window flies the controller's own solve; after the safe law, the
  // first tick after the re-initialization, spread over at most max_reinit_ticks preparations.
  for (const double end : {3.3, 4.1, 5.5, 7.4, 9.2, 13.5 + tick, 15.06}) {
    EXPECT_TRUE(own_solve(statuses(r, end, end + tick))) << "after the window ending at " << end << " s";
  }
  const int max_reinit = app::ControllerSettings<double>{}.max_reinit_ticks;
  double recovered_at = -1.0;
  for (const TickRecord& t : r.log) {
    if (t.t + 1e-9 >= 11.3 && (t.status == "solved" || t.status == "suboptimal")) {
      recovered_at = t.t;
      break;
    }
  }
  EXPECT_GE(recovered_at, 11.3 + tick);
  EXPECT_LE(recovered_at, 11.3 + (max_reinit + 1) * tick);
  EXPECT_EQ(statuses(r, 11.3, recovered_at), std::set<std::string>{"safe_law"});
  RecordProperty("reinitialization_s", std::to_string(recovered_at - 11.3));
  // Every tick of the overrun window reads as late on the controller's clock; the tick whose clock jumps back
  // reads as taking no time. (Other ticks may overrun too on a slow build: the clock is the host's.)
  int late = 0;
  for (const TickRecord& t : r.log) {
    if (in_window(f.overrun, t.t)) late += t.overrun ? 1 : 0;
    if (std::fabs(t.t - f.clock_jump_time) < 1e-9) {
      EXPECT_FALSE(t.overrun);
    }
  }
  EXPECT_EQ(late, 10);
  EXPECT_GE(r.report.overruns, 10);
}

}  // namespace
}  // namespace rocket::sim
