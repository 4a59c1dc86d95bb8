// The fixed-tick controller: bounded commands, invalid measurements, recovery, no heap. Forced solver failures,
// the safe law and its recovery: test_fault_injection.cpp.
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "firmware/app/flight_controller.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "host_sim/instances/landing_f64.hpp"
#include "tests/support/alloc_counter.hpp"

namespace rocket::app {
namespace {

using T = double;
using Dims = mpc::LandingOcpDims;
using Controller = FlightController<T, Dims>;

std::uint64_t fake_now(void* ctx) { return (*static_cast<std::uint64_t*>(ctx) += 1000U); }

struct Fixture : ::testing::Test {
  static Controller& controller() {
    static Controller c;  // large: static storage, as on the target
    return c;
  }
  void SetUp() override {
    clock.now_ns = &fake_now;
    clock.context = &fake_time;
    controller().configure(mpc::landing_config<T>(), mpc::SqpSettings<T>{}, ControllerSettings<T>{}, clock);
    x << 100, 600, 1.04, 0, 0, 0;
  }
  // Plant stand-in: the model itself over one tick.
  void advance(const ControlOutput<T>& o) {
    model::Input<T> u(o.command.thrust, o.command.nozzle);
    const auto p = model::model_parameters(controller().ocp().vehicle);
    x = model::rk4_step<20>(x, u, p, T(0.02));
  }
  void expect_bounded(const ControlOutput<T>& o) {
    const auto& v = controller().ocp().vehicle;
    ASSERT_TRUE(std::isfinite(o.command.thrust) && std::isfinite(o.command.nozzle));
    EXPECT_GE(o.command.thrust, v.thrust_min);
    EXPECT_LE(o.command.thrust, v.thrust_max);
    EXPECT_LE(std::fabs(o.command.nozzle), v.nozzle_max);
  }
  std::uint64_t fake_time = 0;
  MonotonicClock clock;
  model::State<T> x;
};

TEST_F(Fixture, WithoutPreflightTheSafeLawFliesWhileThePlanIsInitializedOverTicks) {
  int reinit = 0;
  for (int i = 0; i < 80; ++i) {
    const auto o = controller().step(x);
    expect_bounded(o);
    EXPECT_LE(o.telemetry.tick_qp_iterations, controller().settings().tick_qp_iterations);
    if (o.telemetry.reinitializing) {
      ++reinit;
      EXPECT_EQ(o.status, ControllerStatus::SafeLaw);
      EXPECT_EQ(reinit, i + 1);  // only the first ticks
    } else {
      EXPECT_TRUE(o.status == ControllerStatus::Optimal || o.status == ControllerStatus::SuboptimalSolve)
          << "tick " << i << ": " << to_string(o.status);
    }
    advance(o);
  }
  EXPECT_GE(reinit, 1);
  EXPECT_LE(reinit, controller().settings().max_reinit_ticks);
}

TEST_F(Fixture, InvalidMeasurementsNeverReachTheSolverAndTheLoopRecovers) {
  ASSERT_TRUE(mpc::usable(controller().initialize(x, controller().settings().init_sqp_iterations)));
  for (int i = 0; i < 5; ++i) advance(controller().step(x));
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  model::State<T> bad[3] = {x, x, x};
  bad[0][1] = nan;
  bad[1][4] = inf;
  bad[2][2] = T(40);  // implausible attitude
  for (const auto& b : bad) {
    const auto o = controller().step(b);
    expect_bounded(o);
    EXPECT_EQ(o.status, ControllerStatus::InvalidMeasurement);
    EXPECT_NE(o.telemetry.measurement, MeasurementStatus::Valid);
    advance(o);
  }
  const auto o = controller().step(x);
  expect_bounded(o);
  EXPECT_TRUE(o.status == ControllerStatus::Optimal || o.status == ControllerStatus::SuboptimalSolve)
      << to_string(o.status);
}

// With the navigation filter (the flight configuration).
struct FilterFixture : Fixture {
  void SetUp() override {
    Fixture::SetUp();
    ControllerSettings<T> settings;
    settings.estimator.enabled = true;
    controller().configure(mpc::landing_config<T>(), mpc::SqpSettings<T>{}, settings, clock);
    ASSERT_TRUE(mpc::usable(controller().initialize(x, settings.init_sqp_iterations)));
  }
};

TEST_F(FilterFixture, TicksFlyTheEstimateAndReportIt) {
  for (int i = 0; i < 20; ++i) {
    const auto o = controller().step(x);
    expect_bounded(o);
    EXPECT_EQ(o.telemetry.measurement, MeasurementStatus::Valid);
    EXPECT_EQ(o.telemetry.nis_rows, 6);
    EXPECT_TRUE(o.telemetry.estimate.state.allFinite());
    EXPECT_EQ(o.telemetry.predicted_next, o.telemetry.estimate.state);
    advance(o);
  }
  // The model is the plant here: nothing to estimate.
  EXPECT_LT(controller().navigation().estimate().disturbance.cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(controller().navigation().estimate().mass, controller().ocp().vehicle.mass, 1e-6);
}

TEST_F(FilterFixture, InvalidMeasurementsNeverReachTheFilter) {
  for (int i = 0; i < 5; ++i) advance(controller().step(x));
  model::State<T> bad = x;
  bad[4] = std::numeric_limits<T>::quiet_NaN();
  const auto before = controller().navigation().filter_state();
  const auto o = controller().step(bad);
  expect_bounded(o);
  EXPECT_EQ(o.status, ControllerStatus::InvalidMeasurement);
  EXPECT_EQ(o.telemetry.measurement, MeasurementStatus::NonFinite);
  EXPECT_EQ(o.telemetry.nis_rows, 0);
  // The filter predicted one tick (under the command flown) but took nothing from the measurement.
  EXPECT_NE(controller().navigation().filter_state(), before);
  EXPECT_TRUE(controller().navigation().filter_state().allFinite());
  advance(o);
  model::State<T> outlier = x;
  outlier[1] += 50.0;  // 100 measurement standard deviations
  EXPECT_EQ(controller().step(outlier).telemetry.measurement, MeasurementStatus::Inconsistent);
}

// Ticks lost between two measurements (the PIL loop's dropped frames): coasting through them on the held
// command keeps the estimate on the plant, so the next measurement passes the gate.
TEST_F(FilterFixture, CoastingThroughLostTicksKeepsTheEstimateOnThePlant) {
  for (int i = 0; i < 100; ++i) advance(controller().step(x));
  const auto o = controller().step(x);
  advance(o);                               // its own tick
  const int lost = Controller::kMaxCoastTicks;  // the most it coasts through
  for (int i = 0; i < lost; ++i) advance(o);    // on the held command, the controller not running
  controller().coast(lost);
  const auto next = controller().step(x);
  EXPECT_EQ(next.telemetry.measurement, MeasurementStatus::Valid);
  EXPECT_LT(std::fabs(controller().navigation().estimate().state[1] - x[1]), 0.5);
}

TEST_F(Fixture, AllocationCounterSeesHeapUse) {
  // The counter itself works (otherwise the zero count below would prove nothing).
  const long n = rocket::test::allocations_during([] {
    Eigen::internal::set_is_malloc_allowed(true);  // this block allocates on purpose
    void* volatile m = std::malloc(64);           // volatile: keep the pair from being optimized away
    std::free(m);
    int* volatile p = new int(3);
    delete p;
  });
  EXPECT_GE(n, 2);
}

TEST_F(FilterFixture, NoHeapAllocationPerTickWithTheFilter) {
  advance(controller().step(x));
  const long n = rocket::test::allocations_during([&] {
    for (int i = 0; i < 50; ++i) advance(controller().step(x));
    controller().coast(3);
    (void)controller().step_without_measurement();
  });
  EXPECT_EQ(n, 0);
}

TEST_F(Fixture, NoHeapAllocationPerTick) {
  for (int i = 0; i < 60; ++i) advance(controller().step(x));  // through the re-initialization
  const long n = rocket::test::allocations_during([&] {
    for (int i = 0; i < 50; ++i) advance(controller().step(x));
    model::State<T> nan_state = x;
    nan_state[0] = std::numeric_limits<T>::quiet_NaN();
    advance(controller().step(nan_state));
  });
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace rocket::app
