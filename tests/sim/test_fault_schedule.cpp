// The [faults] section turned into per-tick faults (host_sim/sim/fault_schedule.hpp): windows, measurement
// faults, the QP fault of a tick, the faulty clock; and the simulator's fallback for a controller without a
// missing-measurement path.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/sim/fault_schedule.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim {
namespace {

Vec6 measured() {
  Vec6 m;
  m << 100.0, 600.0, 1.04, 1.0, -2.0, 0.1;
  return m;
}

TEST(SimFaults, WindowsAreHalfOpenAndEmptyByDefault) {
  EXPECT_TRUE(no_faults(FaultsConfig{}));
  const Vec2 w(1.0, 1.1);
  EXPECT_FALSE(in_window(w, 0.98));
  EXPECT_TRUE(in_window(w, 50 * 0.02));  // 1.0000000000000002 or 0.9999999999999999: inside either way
  EXPECT_TRUE(in_window(w, 1.08));
  EXPECT_FALSE(in_window(w, 55 * 0.02));
  EXPECT_FALSE(in_window(Vec2::Zero(), 0.0));
  FaultsConfig jump;
  jump.clock_jump = 1.0;
  EXPECT_FALSE(no_faults(jump));
}

TEST(SimFaults, MeasurementFaults) {
  FaultsConfig f;
  f.measurement_nan = Vec2(1.0, 2.0);
  f.measurement_inf = Vec2(3.0, 4.0);
  f.component = 2;
  f.measurement_frozen = Vec2(5.0, 6.0);
  f.measurement_missing = Vec2(7.0, 8.0);
  f.measurement_outlier = Vec2(9.0, 10.0);
  f.outlier_offset << 0.0, 40.0, 0.0, 0.0, 0.0, 0.0;
  MeasurementFaults faults(f);
  EXPECT_EQ(*faults.apply(0.5, measured()), measured());
  const Vec6 nan = *faults.apply(1.5, measured());
  EXPECT_TRUE(std::isnan(nan(2)));
  EXPECT_EQ(nan.head<2>(), measured().head<2>());
  EXPECT_EQ(faults.apply(3.5, measured())->coeff(2), INFINITY);
  const Vec6 first = *faults.apply(5.0, measured());
  EXPECT_EQ(first, measured());
  EXPECT_EQ(*faults.apply(5.5, measured() * 2.0), first);  // repeats the window's first value bit for bit
  EXPECT_EQ(*faults.apply(6.0, measured() * 2.0), measured() * 2.0);
  EXPECT_FALSE(faults.apply(7.0, measured()).has_value());
  EXPECT_EQ(faults.apply(9.5, measured())->coeff(1), 640.0);
}

TEST(SimFaults, QpFaultOfATick) {
  FaultsConfig f;
  f.qp_failure = Vec2(1.0, 2.0);
  f.qp_iteration_cap = Vec2(1.5, 3.0);
  f.qp_nonfinite = Vec2(1.8, 1.9);
  EXPECT_EQ(qp_fault_at(f, 0.5), QpFault::None);
  EXPECT_EQ(qp_fault_at(f, 1.2), QpFault::Failure);
  EXPECT_EQ(qp_fault_at(f, 1.6), QpFault::Failure);  // overlapping windows: the harsher fault
  EXPECT_EQ(qp_fault_at(f, 1.85), QpFault::NonFiniteData);
  EXPECT_EQ(qp_fault_at(f, 2.5), QpFault::IterationCap);
}

TEST(SimFaults, ClockOverrunsInsideTheTickAndJumpsOnce) {
  FaultsConfig f;
  f.overrun = Vec2(1.0, 1.1);
  f.overrun_delay = 0.03;
  f.clock_jump_time = 2.0;
  f.clock_jump = -1.0;
  FaultClock clock(f);
  const std::uint64_t base = 10'000'000'000;
  clock.begin_tick(0.5);
  EXPECT_EQ(clock.read(base), base);
  EXPECT_EQ(clock.read(base + 5), base + 5);
  clock.begin_tick(1.0);
  EXPECT_EQ(clock.read(base + 10), base + 10);               // the tick's first reading is on time...
  EXPECT_EQ(clock.read(base + 20), base + 20 + 30'000'000);  // ...its later ones late by the delay
  clock.begin_tick(2.0);
  const std::uint64_t before = clock.read(base + 30);
  EXPECT_EQ(clock.read(base + 40), before + 10 - 1'000'000'000);  // one second back, inside the tick
  clock.begin_tick(2.5);
  (void)clock.read(base + 50);
  EXPECT_EQ(clock.read(base + 60), base + 60 + 30'000'000 - 1'000'000'000);  // once only
}

// A controller without a missing-measurement path: the simulator holds its last command.
class Constant final : public Controller {
 public:
  void reset(const Scenario&) override {}
  ControllerOutput step(double, const Vec6&) override {
    ControllerOutput o;
    o.thrust = 250.0;
    o.nozzle = 0.01;
    return o;
  }
  std::string name() const override { return "constant"; }
};

TEST(SimFaults, MissingMeasurementHoldsTheLastCommandOfAControllerWithoutAFallback) {
  Scenario s = reference_scenario();
  s.faults.measurement_missing = Vec2(0.1, 0.2);
  s.simulation.t_max = 0.4;
  Constant c;
  auto plant = make_plant("rk4", s);
  const SimulationResult r = simulate(s, c, *plant);
  ASSERT_EQ(r.report.status_counts.at("measurement_missing"), 5);
  for (const TickRecord& tick : r.log) {
    EXPECT_EQ(tick.command, Vec2(250.0, 0.01));
    EXPECT_EQ(tick.status == "measurement_missing", in_window(s.faults.measurement_missing, tick.t));
    EXPECT_EQ(tick.measurement.array().isNaN().all(), in_window(s.faults.measurement_missing, tick.t));
  }
}

}  // namespace
}  // namespace rocket::sim
