// Fault injection into the flight controller (docs/faults.md): measurement faults (NaN, Inf, out of range,
// frozen, missing, outliers), solver faults through the test-only hook (iteration cap, failure, non-finite data,
// a run of failures into the safe law), timing faults through the injected clock (overrun, jumps both ways).
// Every tick of every case: a finite command inside the actuator box, and the tick's work (feedback and
// preparation) within its budget (docs/tick-contract.md); during the fault the status names it; after it the
// controller is back on its own solve within the stated number of ticks. With the advanced-step RTI a
// tick's QP is solved in its preparation, so a solver fault shows in the status of the next tick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include "firmware/app/flight_controller.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "host_sim/instances/landing_f64.hpp"

namespace rocket::app {
namespace {

using T = double;
using Dims = mpc::LandingOcpDims;
using Controller = FlightController<T, Dims>;
using State = model::State<T>;

// [ns] fake clock: per_call ns per reading; `jump` ns added (or taken, if negative) at reading number
// jump_at_call of the next tick (0 = its first reading).
struct FakeClock {
  std::uint64_t t = 1'000'000'000'000ULL;
  std::uint64_t per_call = 1000;
  std::int64_t jump = 0;
  int jump_at_call = -1;
  static std::uint64_t now(void* ctx) {
    auto* c = static_cast<FakeClock*>(ctx);
    c->t += c->per_call;
    if (c->jump_at_call == 0) c->t = static_cast<std::uint64_t>(static_cast<std::int64_t>(c->t) + c->jump);
    if (c->jump_at_call >= 0) --c->jump_at_call;
    return c->t;
  }
};

// The QP fault of every solve while set.
struct QpScript {
  QpFault fault = QpFault::None;
  int faulted_solves = 0;
  static QpFault next(void* ctx) {
    auto* s = static_cast<QpScript*>(ctx);
    if (s->fault != QpFault::None) ++s->faulted_solves;
    return s->fault;
  }
};

bool on_own_solve(ControllerStatus s) { return s == ControllerStatus::Optimal || s == ControllerStatus::SuboptimalSolve; }

struct Faults : ::testing::Test {
  static Controller& controller() {
    static Controller c;  // large: static storage, as on the target
    return c;
  }
  void SetUp() override { configure(ControllerSettings<T>{}); }
  void configure(const ControllerSettings<T>& settings) {
    clock.now_ns = &FakeClock::now;
    clock.context = &fake;
    controller().configure(mpc::landing_config<T>(), mpc::SqpSettings<T>{}, settings, clock);
    FaultHook hook;
    hook.next_qp = &QpScript::next;
    hook.context = &script;
    controller().set_fault_hook(hook);
    x << 100, 600, 1.04, 0, 0, 0;
    ASSERT_TRUE(mpc::usable(controller().initialize(x, settings.init_sqp_iterations)));
  }
  // Plant stand-in: the model itself over one tick.
  void advance(const ControlOutput<T>& o) {
    const model::Input<T> u(o.command.thrust, o.command.nozzle);
    x = model::rk4_step<20>(x, u, model::model_parameters(controller().ocp().vehicle), controller().settings().tick);
  }
  // One tick (measured or not), with the checks every tick must pass.
  ControlOutput<T> tick(const std::function<ControlOutput<T>()>& step) {
    const ControlOutput<T> o = step();
    const auto& v = controller().ocp().vehicle;
    EXPECT_TRUE(std::isfinite(o.command.thrust) && std::isfinite(o.command.nozzle));
    EXPECT_GE(o.command.thrust, v.thrust_min);
    EXPECT_LE(o.command.thrust, v.thrust_max);
    EXPECT_LE(std::fabs(o.command.nozzle), v.nozzle_max);
    const ControllerSettings<T>& s = controller().settings();
    EXPECT_LE(o.telemetry.tick_qp_iterations, s.tick_qp_iterations);
    EXPECT_LE(o.telemetry.tick_sqp_iterations, s.tick_sqp_iterations);
    max_qp_iterations = std::max(max_qp_iterations, o.telemetry.tick_qp_iterations);
    advance(o);
    return o;
  }
  ControlOutput<T> measured(const State& m) {
    return tick([&] { return controller().step(m); });
  }
  ControlOutput<T> nominal() { return measured(x); }
  // Ticks after a fault until the command comes from the controller's own solve again (1 = the first).
  int ticks_to_recover(int limit = 50) {
    for (int i = 1; i <= limit; ++i) {
      if (on_own_solve(nominal().status)) return i;
    }
    return limit + 1;
  }
  void fly_nominal(int ticks) {
    for (int i = 0; i < ticks; ++i) {
      const ControlOutput<T> o = nominal();
      EXPECT_TRUE(on_own_solve(o.status)) << "tick " << i << ": " << to_string(o.status) << ", measurement "
                                          << static_cast<int>(o.telemetry.measurement) << ", sqp "
                                          << mpc::to_string(o.telemetry.sqp_status);
    }
  }

  FakeClock fake;
  QpScript script;
  MonotonicClock clock;
  State x;
  int max_qp_iterations = 0;
};

// --- Measurements ---------------------------------------------------------------------------------------

void expect_rejected(const ControlOutput<T>& o, MeasurementStatus why) {
  EXPECT_EQ(o.status, ControllerStatus::InvalidMeasurement);
  EXPECT_EQ(o.telemetry.measurement, why) << to_string(o.telemetry.measurement);
}

TEST_F(Faults, NonFiniteMeasurementsAreRejectedAndTheLoopRecoversAtOnce) {
  fly_nominal(10);
  for (int i = 0; i < 8; ++i) {
    State m = x;
    m[i % 6] = (i % 2 == 0) ? std::numeric_limits<T>::quiet_NaN() : std::numeric_limits<T>::infinity();
    expect_rejected(measured(m), MeasurementStatus::NonFinite);
  }
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, OutOfRangeMeasurementsAreRejected) {
  fly_nominal(10);
  const T far[6] = {2e5, -2e5, 4.0, 2e3, -2e3, 80.0};
  for (int i = 0; i < 6; ++i) {
    State m = x;
    m[i] = far[i];
    expect_rejected(measured(m), MeasurementStatus::OutOfRange);
  }
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, FrozenMeasurementIsRejectedUntilTheSensorMovesAgain) {
  fly_nominal(10);
  const State stuck = x;
  EXPECT_TRUE(on_own_solve(measured(stuck).status));  // the first copy is still a new measurement
  for (int i = 0; i < 15; ++i) expect_rejected(measured(stuck), MeasurementStatus::Frozen);
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, RejectedTicksSolveAroundTheDeadReckonedState) {
  // The stand-in plant is the model: dead reckoning tracks the truth, and the solves around it fly the landing
  // as the measured ticks would (to the rounding of the one-step prediction).
  fly_nominal(10);
  const State stuck = x;
  EXPECT_TRUE(on_own_solve(measured(stuck).status));
  for (int i = 0; i < 30; ++i) {
    const auto o = measured(stuck);
    expect_rejected(o, MeasurementStatus::Frozen);
    EXPECT_TRUE(mpc::usable(o.telemetry.sqp_status)) << to_string(o.telemetry.sqp_status);
    EXPECT_GT(o.telemetry.qp_iterations, 0);
    EXPECT_LT((o.telemetry.predicted_next - x).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, MissingMeasurementsFlyThePlanAndTheLoopRecoversAtOnce) {
  fly_nominal(10);
  for (int i = 0; i < 8; ++i) {  // fewer than max_rejected_ticks: the gate still applies when data returns
    const auto o = tick([] { return controller().step_without_measurement(); });
    expect_rejected(o, MeasurementStatus::Missing);
    EXPECT_EQ(o.telemetry.consecutive_rejected, i + 1);
  }
  EXPECT_EQ(ticks_to_recover(), 1);  // the dead-reckoned prediction lets the returning measurement in
}

TEST_F(Faults, BurstOfOutliersIsRejectedByTheInnovationGate) {
  fly_nominal(10);
  const T offset[6] = {40.0, -25.0, 0.6, 12.0, -9.0, 2.5};  // each beyond its gate, alone
  for (int i = 0; i < 6; ++i) {
    State m = x;
    m[i] += offset[i];
    expect_rejected(measured(m), MeasurementStatus::Inconsistent);
  }
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, AMeasurementStillInconsistentAfterTheRejectionLimitIsAccepted) {
  // The prediction itself can be wrong (a long outage, a wrong model): the gate must not lock the sensor out.
  fly_nominal(10);
  const int limit = controller().settings().max_rejected_ticks;
  const State shifted_by = (State() << 30.0, 0, 0, 0, 0, 0).finished();
  for (int i = 0; i < limit; ++i) expect_rejected(measured(State(x + shifted_by)), MeasurementStatus::Inconsistent);
  const auto o = measured(State(x + shifted_by));
  EXPECT_EQ(o.telemetry.measurement, MeasurementStatus::Valid);
  EXPECT_TRUE(on_own_solve(o.status)) << to_string(o.status);
}

// --- Solver ---------------------------------------------------------------------------------------------

TEST_F(Faults, QpForcedToItsIterationCapGivesASuboptimalPlanOfBoundedWork) {
  fly_nominal(10);
  const mpc::SqpSettings<T> sqp{};
  script.fault = QpFault::IterationCap;
  EXPECT_TRUE(on_own_solve(nominal().status));  // its command was prepared before the fault
  for (int i = 0; i < 5; ++i) {
    const auto o = nominal();
    EXPECT_EQ(o.status, ControllerStatus::SuboptimalSolve) << to_string(o.status);
    EXPECT_EQ(o.telemetry.sqp_status, mpc::SqpStatus::QpMaxIterations) << mpc::to_string(o.telemetry.sqp_status);
    EXPECT_EQ(o.telemetry.qp_iterations, sqp.rti_qp_max_iterations);  // the cap, exactly: no retry is paid
    EXPECT_FALSE(o.telemetry.feedback_qp);  // still the first-order correction of the (capped) prepared QP
  }
  EXPECT_GT(script.faulted_solves, 0);
  script.fault = QpFault::None;
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, QpFailureFliesThePreviousPlan) {
  fly_nominal(10);
  script.fault = QpFault::Failure;
  EXPECT_TRUE(on_own_solve(nominal().status));  // prepared before the fault; its preparation fails
  for (int i = 0; i < controller().settings().max_consecutive_failures; ++i) {
    const auto o = nominal();
    EXPECT_EQ(o.status, ControllerStatus::PreviousPlan) << to_string(o.status);
    EXPECT_EQ(o.telemetry.sqp_status, mpc::SqpStatus::QpFailed);
    EXPECT_EQ(o.telemetry.consecutive_failures, i + 1);
    EXPECT_TRUE(o.telemetry.feedback_qp);  // nothing prepared: the QP at the measurement, within the budget
  }
  script.fault = QpFault::None;
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, NonFiniteQpDataIsCaughtBeforeTheSolve) {
  fly_nominal(10);
  script.fault = QpFault::NonFiniteData;
  EXPECT_TRUE(on_own_solve(nominal().status));
  for (int i = 0; i < 3; ++i) {
    const auto o = nominal();
    EXPECT_EQ(o.status, ControllerStatus::PreviousPlan) << to_string(o.status);
    EXPECT_EQ(o.telemetry.qp_status, qp::QpStatus::InvalidInput) << qp::to_string(o.telemetry.qp_status);
  }
  script.fault = QpFault::None;
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, RunOfFailuresReachesTheSafeLawAndTheReinitializationIsSpreadOverTicks) {
  fly_nominal(10);
  script.fault = QpFault::Failure;
  const int to_safe_law = controller().settings().max_consecutive_failures + 2;  // +1: the prepared tick
  for (int i = 0; i < to_safe_law + 5; ++i) {
    const auto o = nominal();
    const ControllerStatus expected = i == 0 ? o.status
                                      : i + 1 < to_safe_law ? ControllerStatus::PreviousPlan
                                                            : ControllerStatus::SafeLaw;
    EXPECT_EQ(o.status, expected) << "tick " << i << ": " << to_string(o.status);
    if (i + 1 > to_safe_law) {
      EXPECT_TRUE(o.telemetry.reinitializing) << "tick " << i;
    }
  }
  script.fault = QpFault::None;
  // Re-initializing: the safe law flies, each preparation takes its share of the SQP iterations.
  int reinit_ticks = 0;
  ControlOutput<T> o = nominal();
  while (o.telemetry.reinitializing && reinit_ticks < 200) {
    EXPECT_EQ(o.status, ControllerStatus::SafeLaw);
    EXPECT_LE(o.telemetry.tick_sqp_iterations, controller().settings().reinit_sqp_iterations);
    ++reinit_ticks;
    o = nominal();
  }
  EXPECT_GE(reinit_ticks, 1);
  EXPECT_LE(reinit_ticks, controller().settings().max_reinit_ticks);
  EXPECT_LE(ticks_to_recover(), controller().settings().recovery_ticks + 1);
  fly_nominal(20);
  RecordProperty("reinitialization_ticks", reinit_ticks);
}

TEST_F(Faults, WithoutPreflightTheFirstTicksReinitializeUnderTheSafeLawWithinTheBudget) {
  controller().reset();
  int reinit_ticks = 0;
  ControlOutput<T> o = nominal();
  EXPECT_TRUE(o.telemetry.reinitializing);
  while (o.telemetry.reinitializing && reinit_ticks < 200) {
    EXPECT_EQ(o.status, ControllerStatus::SafeLaw);
    ++reinit_ticks;
    o = nominal();
  }
  EXPECT_LE(reinit_ticks, controller().settings().max_reinit_ticks);
  fly_nominal(20);
  RecordProperty("reinitialization_ticks", reinit_ticks);
}

// --- Timing ---------------------------------------------------------------------------------------------

TEST_F(Faults, OverrunningTickIsReportedAndTheNextIsOnTime) {
  fly_nominal(5);
  fake.per_call = 30'000'000;  // 30 ms per clock reading: the tick (20 ms) returns late
  const auto late = nominal();
  EXPECT_TRUE(late.telemetry.overrun);
  EXPECT_TRUE(on_own_solve(late.status));
  fake.per_call = 1000;
  const auto next = nominal();
  EXPECT_FALSE(next.telemetry.overrun);
  EXPECT_TRUE(on_own_solve(next.status));
}

TEST_F(Faults, ClockJumpingBackwardsGivesZeroDurationsNotWrappedOnes) {
  fly_nominal(5);
  fake.jump = -500'000'000;  // half a second back, between the tick's first and second reading
  fake.jump_at_call = 1;
  const auto o = nominal();
  EXPECT_LE(o.telemetry.total_ns, 20'000'000U);
  EXPECT_LE(o.telemetry.feedback_ns, 20'000'000U);
  EXPECT_FALSE(o.telemetry.overrun);
  EXPECT_TRUE(on_own_solve(o.status));
  fly_nominal(5);
}

TEST_F(Faults, ClockJumpingForwardEndsAFullSqpSolveAtTheBudget) {
  ControllerSettings<T> s;
  s.mode = SolverMode::FullSqp;
  s.tick_qp_iterations = 1000;
  s.tick_sqp_iterations = 50;
  s.budget_ns = 50'000'000;  // 50 ms
  configure(s);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(on_own_solve(nominal().status));
  fake.jump = 1'000'000'000;  // one second forward inside the tick
  fake.jump_at_call = 1;
  const auto o = nominal();
  EXPECT_EQ(o.telemetry.sqp_status, mpc::SqpStatus::BudgetExhausted) << mpc::to_string(o.telemetry.sqp_status);
  EXPECT_EQ(o.status, ControllerStatus::SuboptimalSolve);
  EXPECT_TRUE(o.telemetry.overrun);
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, ClockJumpingForwardStopsTheRtiQpInsideItsIterations) {
  ControllerSettings<T> s;
  s.budget_ns = 10'000'000;  // 10 ms of the 20 ms tick
  configure(s);
  fly_nominal(5);
  // One second forward inside the RTI QP's iterations: at reading 5 (4 and 5 stop the QP; at 3 the jump comes
  // before it; at 8 after it, a QP that converges within its first iterations).
  fake.jump = 1'000'000'000;
  fake.jump_at_call = 5;
  const auto late = nominal();
  EXPECT_TRUE(late.telemetry.overrun);
  EXPECT_TRUE(on_own_solve(late.status));
  const auto o = nominal();  // flies the plan of the QP the deadline stopped
  EXPECT_EQ(o.telemetry.sqp_status, mpc::SqpStatus::BudgetExhausted) << mpc::to_string(o.telemetry.sqp_status);
  EXPECT_EQ(o.telemetry.qp_status, qp::QpStatus::BudgetExhausted) << qp::to_string(o.telemetry.qp_status);
  EXPECT_LT(o.telemetry.qp_iterations, mpc::SqpSettings<T>{}.rti_qp_max_iterations);
  EXPECT_EQ(o.status, ControllerStatus::SuboptimalSolve);
  EXPECT_EQ(ticks_to_recover(), 1);
}

TEST_F(Faults, EveryTickOfEveryFaultStaysWithinTheTickBudget) {
  // Every solver fault, one after the other, long enough to reach the safe law and re-initialize: no tick
  // (the check in tick()) exceeds the budget, retries and re-initialization included.
  fly_nominal(5);
  for (QpFault f : {QpFault::IterationCap, QpFault::Failure, QpFault::NonFiniteData}) {
    script.fault = f;
    for (int i = 0; i < controller().settings().max_consecutive_failures + 4; ++i) (void)nominal();
    script.fault = QpFault::None;
    EXPECT_LE(ticks_to_recover(controller().settings().max_reinit_ticks + 2),
              controller().settings().max_reinit_ticks + 1)
        << to_string(f);
    fly_nominal(3);
  }
  EXPECT_LE(max_qp_iterations, controller().settings().tick_qp_iterations);
  RecordProperty("max_qp_iterations_per_tick", max_qp_iterations);
}

}  // namespace
}  // namespace rocket::app
