// Closed-loop simulator: outcome classification, command checks, delays, noise and the report.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "host_sim/common/errors.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/plant/rk4_plant.hpp"
#include "host_sim/sim/report.hpp"
#include "host_sim/sim/simulator.hpp"
#include "sim_test_util.hpp"

namespace rocket::sim {
namespace {

using test::command;
using test::ScriptedController;

Scenario drop_scenario(double y0) {
  Scenario s = reference_scenario();
  s.initial.state << s.target.x, y0, 0.0, 0.0, 0.0, 0.0;
  return s;
}

SimulationResult run(const Scenario& s, Controller& c) {
  auto plant = make_plant("rk4", s);
  return simulate(s, c, *plant);
}

ScriptedController engine_off() {
  return ScriptedController([](int, double, const Vec6&) { return command(0.0, 0.0); });
}

TEST(SimLoop, SoftDropIsLanded) {
  // From 1 cm at rest over the pad: |vy| = sqrt(2 g 0.01) = 0.443 m/s < 0.5.
  const Scenario s = drop_scenario(0.01);
  ScriptedController c = engine_off();
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.outcome, Outcome::kLanded) << r.report.outcome_detail;
  ASSERT_TRUE(r.report.touchdown);
  EXPECT_NEAR(r.report.touchdown->vy, -std::sqrt(2.0 * s.vehicle.gravity * 0.01), 1e-9);
  EXPECT_EQ(r.report.touchdown->x_err, 0.0);
  EXPECT_TRUE(r.report.failed_checks.empty());
  EXPECT_EQ(r.report.ticks, 3);  // touchdown at 0.045 s: ticks at 0, 0.02, 0.04
  EXPECT_EQ(c.resets, 1);
}

TEST(SimLoop, FastDropIsHardLanding) {
  const Scenario s = drop_scenario(1.0);
  ScriptedController c = engine_off();
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.outcome, Outcome::kHardLanding);
  ASSERT_EQ(r.report.failed_checks.size(), 1U);
  EXPECT_EQ(r.report.failed_checks[0], "vy");
  EXPECT_NE(r.report.outcome_detail.find("|vy|"), std::string::npos);
}

TEST(SimLoop, OffPadTouchdownIsHardLanding) {
  Scenario s = drop_scenario(0.01);
  s.initial.state(gen::kX) = s.target.x + 0.6;
  ScriptedController c = engine_off();
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.outcome, Outcome::kHardLanding);
  ASSERT_EQ(r.report.failed_checks.size(), 1U);
  EXPECT_EQ(r.report.failed_checks[0], "x_err");
  EXPECT_NEAR(r.report.touchdown->x_err, 0.6, 1e-12);
  EXPECT_NEAR(r.report.touchdown->x, s.target.x + 0.6, 1e-12);  // absolute x
}

TEST(SimLoop, HoverIsTimeout) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 2.0;
  ScriptedController c([&s](int, double, const Vec6&) { return command(s.vehicle.mass * s.vehicle.gravity, 0.0); });
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.outcome, Outcome::kTimeout);
  EXPECT_FALSE(r.report.touchdown);
  EXPECT_EQ(r.report.ticks, 100);
  EXPECT_DOUBLE_EQ(r.report.t_end, 2.0);
  EXPECT_NEAR(r.report.min_height, 100.0, 1e-6);
  EXPECT_EQ(r.report.status_counts.at("solved"), 100);
}

TEST(SimLoop, LateSoftTouchdownIsTimeout) {
  Scenario s = drop_scenario(0.01);
  s.touchdown.t_max = 0.01;  // touchdown at 0.045 s is too late
  s.simulation.t_max = 1.0;
  ScriptedController c = engine_off();
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.outcome, Outcome::kTimeout);
  ASSERT_TRUE(r.report.touchdown);
  ASSERT_EQ(r.report.failed_checks.size(), 1U);
  EXPECT_EQ(r.report.failed_checks[0], "t_max");
}

TEST(SimLoop, SpinIsDiverged) {
  Scenario s = drop_scenario(500.0);
  s.simulation.max_alpha_rate = 1.0;
  ScriptedController c([&s](int, double, const Vec6&) { return command(s.vehicle.thrust_max, s.vehicle.nozzle_max); });
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.outcome, Outcome::kDiverged);
  EXPECT_FALSE(r.report.touchdown);
  EXPECT_NE(r.report.outcome_detail.find("max_alpha_rate"), std::string::npos);
  // alpha'' = (r/I) F sin(theta) = 4.67 rad/s^2 -> |alpha_rate| > 1 after 0.214 s, detected at the 11th tick.
  EXPECT_EQ(r.report.ticks, 11);
}

TEST(SimLoop, FlyAwayIsDiverged) {
  Scenario s = drop_scenario(10.0);
  s.simulation.max_distance = 20.0;
  ScriptedController c([&s](int, double, const Vec6&) { return command(s.vehicle.thrust_max, 0.0); });
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.outcome, Outcome::kDiverged);
  EXPECT_GT(r.report.final_state(gen::kY), 20.0);
}

TEST(SimLoop, NonFiniteCommandsAreCountedAndNeverReachThePlant) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ScriptedController c([nan, inf](int tick, double, const Vec6&) {
    if (tick == 3) return command(nan, 0.0);
    if (tick == 5) return command(200.0, inf);
    return command(100.0 + tick, 0.01 * tick);
  });
  const SimulationResult r = run(s, c);  // Rk4Plant throws on a non-finite command
  EXPECT_EQ(r.report.nonfinite_commands, 2);
  EXPECT_EQ(r.report.command_bounds_violated, 0);
  ASSERT_EQ(r.log.size(), 10U);
  EXPECT_TRUE(r.log[3].nonfinite);
  EXPECT_EQ(r.log[3].applied, r.log[2].applied);  // previous command held
  EXPECT_EQ(r.log[5].applied, r.log[4].applied);
  EXPECT_EQ(r.log[6].applied, Vec2(106.0, 0.06));
}

TEST(SimLoop, FirstNonFiniteCommandFallsBackToIdle) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.04;
  ScriptedController c([](int, double, const Vec6&) { return command(std::nan(""), std::nan("")); });
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.nonfinite_commands, 2);
  EXPECT_EQ(r.log[0].applied, Vec2(s.vehicle.thrust_min, 0.0));
}

TEST(SimLoop, OutOfBoundsCommandsAreCountedAndClamped) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.1;
  const double tiny = 0.5 * kCommandBoundsTolerance * s.vehicle.thrust_max;
  ScriptedController c([&s, tiny](int tick, double, const Vec6&) {
    switch (tick) {
      case 0: return command(700.0, 0.0);                        // thrust above
      case 1: return command(100.0, -0.5);                       // nozzle beyond
      case 2: return command(s.vehicle.thrust_max + tiny, 0.0);  // within tolerance: not counted
      case 3: return command(-1.0, 0.0);                         // thrust below
      default: return command(300.0, 0.0);
    }
  });
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.command_bounds_violated, 3);
  EXPECT_EQ(r.report.plant_clamps, 0);  // the plant only received clamped commands
  EXPECT_EQ(r.log[0].applied, Vec2(600.0, 0.0));
  EXPECT_EQ(r.log[1].applied, Vec2(100.0, -0.4));
  EXPECT_FALSE(r.log[2].out_of_bounds);
  EXPECT_EQ(r.log[2].applied, Vec2(600.0, 0.0));
  EXPECT_EQ(r.log[3].applied, Vec2(0.0, 0.0));
  EXPECT_EQ(r.log[0].command, Vec2(700.0, 0.0));  // raw command is logged
}

TEST(SimLoop, PlantActuatorLimitsCanDifferFromTheVehicle) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.1;
  s.plant.thrust_max = 500.0;
  ScriptedController c([](int, double, const Vec6&) { return command(550.0, 0.0); });
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.command_bounds_violated, 0);
  EXPECT_EQ(r.report.plant_clamps, 5);
  EXPECT_EQ(r.log[0].applied, Vec2(500.0, 0.0));
}

TEST(SimLoop, DelayAndActuatorErrors) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.2;
  s.disturbance.delay_ticks = 2;
  s.disturbance.thrust_scale = 0.5;
  s.disturbance.thrust_bias = 10.0;
  s.disturbance.nozzle_bias = 0.01;
  ScriptedController c([](int tick, double, const Vec6&) { return command(100.0 * (tick + 1), 0.0); });
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.log[0].applied, Vec2(0.5 * s.vehicle.thrust_min + 10.0, 0.01));  // idle until the first arrives
  EXPECT_EQ(r.log[1].applied, Vec2(0.5 * s.vehicle.thrust_min + 10.0, 0.01));
  EXPECT_EQ(r.log[2].applied, Vec2(0.5 * 100.0 + 10.0, 0.01));  // tick 0's command
  EXPECT_EQ(r.log[3].applied, Vec2(0.5 * 200.0 + 10.0, 0.01));
}

TEST(SimLoop, SensorBiasAndDelay) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.2;
  s.disturbance.sensor_bias << 1.0, 2.0, 0.0, 0.0, -0.5, 0.0;
  s.disturbance.sensor_delay_ticks = 3;
  std::vector<Vec6> seen;
  ScriptedController c([&seen](int, double, const Vec6& m) {
    seen.push_back(m);
    return command(0.0, 0.0);
  });
  const SimulationResult r = run(s, c);
  ASSERT_EQ(seen.size(), r.log.size());
  for (std::size_t k = 0; k < seen.size(); ++k) {
    const Vec6 truth = k < 3 ? s.initial.state : r.log[k - 3].state;
    EXPECT_EQ(seen[k], truth + s.disturbance.sensor_bias) << "tick " << k;
    EXPECT_EQ(r.log[k].measurement, seen[k]);
  }
}

TEST(SimLoop, ActuatorLagsAndNozzleRateLimit) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.7;
  s.disturbance.thrust_lag = 0.1;
  s.disturbance.nozzle_rate_max = 0.5;
  ScriptedController c([](int, double, const Vec6&) { return command(300.0, 0.3); });
  const SimulationResult r = run(s, c);
  const double idle = s.vehicle.thrust_min;
  // The output after k ticks of 20 ms: a first-order step response in thrust, a 0.5 rad/s ramp in nozzle.
  for (const int k : {1, 5, 20}) {
    const double t = 0.02 * k;
    EXPECT_NEAR(r.log[static_cast<std::size_t>(k - 1)].applied(0), 300.0 + (idle - 300.0) * std::exp(-t / 0.1), 1e-9);
    EXPECT_NEAR(r.log[static_cast<std::size_t>(k - 1)].applied(1), std::min(0.3, 0.5 * t), 1e-12);
  }
  EXPECT_NEAR(r.log.back().applied(1), 0.3, 1e-12);
  // A lag-free run is the plain zero-order hold.
  Scenario plain = drop_scenario(100.0);
  plain.simulation.t_max = 0.1;
  ScriptedController p([](int, double, const Vec6&) { return command(300.0, 0.3); });
  EXPECT_EQ(run(plain, p).log[0].applied, Vec2(300.0, 0.3));
}

TEST(SimLoop, MeasurementNoiseIsSeededAndOnlyOnTheMeasurement) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.2;
  s.disturbance.noise_std << 0.5, 0.5, 0.0, 0.1, 0.1, 0.0;
  auto run_once = [&s]() {
    ScriptedController c([](int, double, const Vec6&) { return command(294.3, 0.0); });
    return run(s, c);
  };
  const SimulationResult a = run_once();
  const SimulationResult b = run_once();
  ASSERT_EQ(a.log.size(), b.log.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].measurement, b.log[i].measurement);
    EXPECT_EQ(a.log[i].measurement(gen::kAlpha), a.log[i].state(gen::kAlpha));  // std 0: exact
    differs = differs || a.log[i].measurement(gen::kX) != a.log[i].state(gen::kX);
  }
  EXPECT_TRUE(differs);
  s.disturbance.seed = 99;
  const SimulationResult c = run_once();
  EXPECT_NE(c.log[0].measurement(gen::kX), a.log[0].measurement(gen::kX));
}

TEST(SimLoop, ReportCountsStatusesAndTimesEveryTick) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.3;
  ScriptedController c([](int tick, double, const Vec6& m) {
    ControllerOutput out = command(250.0, 0.0, tick % 3 == 0 ? "suboptimal" : "solved");
    out.iterations = tick;
    out.predicted_next = m;  // a poor prediction: the state of now
    out.cost = 1.5;
    return out;
  });
  const SimulationResult r = run(s, c);
  EXPECT_EQ(r.report.ticks, 15);
  EXPECT_EQ(r.report.status_counts.at("suboptimal"), 5);
  EXPECT_EQ(r.report.status_counts.at("solved"), 10);
  EXPECT_EQ(r.report.solve_us.count, 15);
  EXPECT_GE(r.report.solve_us.max, r.report.solve_us.median);
  EXPECT_EQ(r.report.iterations.max, 14.0);
  EXPECT_EQ(r.report.iterations.median, 7.0);
  ASSERT_TRUE(r.report.prediction_error_max);
  EXPECT_GT((*r.report.prediction_error_max)(gen::kY), 0.0);
  EXPECT_EQ(r.report.controller, "scripted");
  EXPECT_EQ(r.report.plant, "rk4");
  EXPECT_EQ(r.report.scenario, "reference");
  const auto j = to_json(r.report);
  for (const char* key : {"scenario", "controller", "plant", "outcome", "touchdown", "min_height", "ticks",
                          "command_bounds_violated", "nonfinite_commands", "solve_us", "status_counts"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["touchdown"].is_null());
  EXPECT_EQ(j["status_counts"]["solved"], 10);
  EXPECT_EQ(j["outcome"], "timeout");
}

TEST(SimLoop, ControllerSeesTheScenarioAndTickTimes) {
  Scenario s = drop_scenario(100.0);
  s.simulation.t_max = 0.1;
  s.simulation.rate_hz = 100.0;
  std::vector<double> times;
  ScriptedController c([&times](int, double t, const Vec6&) {
    times.push_back(t);
    return command(294.3, 0.0);
  });
  run(s, c);
  ASSERT_EQ(times.size(), 10U);
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_DOUBLE_EQ(times[k], 0.01 * static_cast<double>(k));
  }
  EXPECT_EQ(c.scenario_.simulation.rate_hz, 100.0);
}

TEST(SimLoop, StatsUseNearestRankP99) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) {
    v.push_back(i);
  }
  const SampleStats st = compute_stats(v);
  EXPECT_EQ(st.count, 100);
  EXPECT_EQ(st.median, 50.5);
  EXPECT_EQ(st.p99, 99.0);
  EXPECT_EQ(st.max, 100.0);
  EXPECT_EQ(st.min, 1.0);
  EXPECT_EQ(st.mean, 50.5);
  EXPECT_EQ(compute_stats({3.0}).p99, 3.0);
  EXPECT_EQ(compute_stats({}).count, 0);
}

TEST(SimLoop, ClassifyOutcomeDirectly) {
  const Scenario s = reference_scenario();
  TouchdownEvent td;
  td.t = 20.0;
  td.state << s.target.x + 0.4, 0.0, 0.009, -0.09, -0.49, 0.019;
  EXPECT_EQ(classify_outcome(td, false, "", s).outcome, Outcome::kLanded);
  td.state(gen::kAlphaRate) = -0.03;
  const OutcomeDecision hard = classify_outcome(td, false, "", s);
  EXPECT_EQ(hard.outcome, Outcome::kHardLanding);
  EXPECT_EQ(hard.failed_checks, std::vector<std::string>{"alpha_rate"});
  EXPECT_EQ(classify_outcome(std::nullopt, true, "non-finite state", s).outcome, Outcome::kDiverged);
  EXPECT_EQ(classify_outcome(std::nullopt, false, "", s).outcome, Outcome::kTimeout);
  EXPECT_STREQ(to_string(Outcome::kHardLanding), "hard_landing");
  Vec6 bad = Vec6::Zero();
  bad(gen::kVy) = std::nan("");
  EXPECT_EQ(divergence_reason(bad, s), "non-finite state");
  EXPECT_EQ(divergence_reason(s.initial.state, s), "");
}

TEST(SimLoop, PlantFactory) {
  const Scenario s = reference_scenario();
  auto plant = make_plant("rk4", s);
  EXPECT_EQ(plant->name(), "rk4");
  EXPECT_EQ(plant->state(), s.initial.state);
  auto chipmunk = make_plant("chipmunk", s);
  EXPECT_EQ(chipmunk->name(), "chipmunk");
  EXPECT_NEAR((chipmunk->state() - s.initial.state).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_THROW(make_plant("ode45", s), UnknownChoiceError);
}

TEST(SimLoop, ControllerRegistry) {
  ControllerRegistry reg;
  reg.reserve("mpc", "later");
  reg.add("off", "engine off", [](const Scenario&) {
    return std::make_unique<ScriptedController>([](int, double, const Vec6&) { return command(0.0, 0.0); });
  });
  EXPECT_TRUE(reg.contains("mpc"));
  EXPECT_FALSE(reg.available("mpc"));
  EXPECT_EQ(reg.names(), (std::vector<std::string>{"mpc", "off"}));
  EXPECT_EQ(reg.available_names(), std::vector<std::string>{"off"});
  const Scenario s = reference_scenario();
  EXPECT_NE(reg.make("off", s), nullptr);
  try {
    reg.make("mpc", s);
    FAIL();
  } catch (const NotImplementedError& e) {
    EXPECT_EQ(std::string(e.what()), "controller 'mpc' is not implemented yet (available: off)");
  }
  EXPECT_THROW(reg.make("nope", s), UnknownChoiceError);
  reg.add("mpc", "now", [](const Scenario&) {
    return std::make_unique<ScriptedController>([](int, double, const Vec6&) { return command(0.0, 0.0); });
  });
  EXPECT_TRUE(reg.available("mpc"));
}

}  // namespace
}  // namespace rocket::sim
