// Target-side fault scenarios, for the tick contract (docs/tick-contract.md): the reference descent with
// faults injected over a window of ticks (a run of QP failures into the safe law and the re-initialization,
// QPs forced to their iteration cap, non-finite QP data, NaN and missing measurements, frames lost on the
// link, which the next tick coasts through before its feedback, and a reset mid-flight).
// Every tick of every scenario, recovery included: a finite command inside the actuator box, and the tick's
// cost (instructions on mps2 under -icount) within ROCKET_TICK_COST_LIMIT when that is set. This image is
// built with ROCKET_FAULT_INJECTION=1 and its own instance of the controller (never a flight image).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "firmware/app/flight_controller.hpp"
#include "firmware/targets/common/board.hpp"
#include "firmware/targets/common/target_formulation.hpp"
#include "firmware/targets/common/target_scalar.hpp"
#include "tests/targets/target_check.hpp"

#if !ROCKET_FAULT_INJECTION
#error "test_faults needs ROCKET_FAULT_INJECTION=1"
#endif
#ifndef ROCKET_TICK_COST_LIMIT
#define ROCKET_TICK_COST_LIMIT 0  // [cost units per tick] 0: reported, not checked
#endif

namespace {
using namespace rocket;
using T = targets::Scalar;
using Flight = app::FlightController<T, targets::TargetLandingDims>;
using State = model::State<T>;

Flight g_flight;  // static: no heap, not on the stack

enum class Kind { QpFailureRun, IterationCap, NonFiniteQp, NanMeasurement, MissingMeasurement, LostFrames, Reset };

struct Scenario {
  const char* name;
  Kind kind;
  int fault_ticks;  // ticks of the fault, from kFaultStart
};

constexpr int kFaultStart = 60;    // [ticks] the faults start 1.2 s into the descent
constexpr int kScenarioTicks = 200;  // [ticks] flown per scenario (the recovery included)
constexpr int kPlantSubsteps = 10;

QpFault g_fault = QpFault::None;
QpFault next_fault(void*) { return g_fault; }

struct Outcome {
  std::uint64_t cost_max = 0;
  int worst_tick = -1;
  bool bounds_ok = true;
  bool recovered = false;  // the last tick flew the controller's own solve
  int reinit_ticks = 0;
};

Outcome fly(const Scenario& sc) {
  const mpc::OcpConfig<T> ocp = targets::target_landing_config<T>();
  const app::ControllerSettings<T> settings = targets::target_controller_settings<T>(T(0.02));
  g_flight.configure(ocp, targets::target_sqp_settings<T>(), settings, targets::board_clock());
  FaultHook hook;
  hook.next_qp = &next_fault;
  g_flight.set_fault_hook(hook);
  g_fault = QpFault::None;
  const model::ModelParams<T> p = model::model_parameters(ocp.vehicle);
  State x;
  for (int i = 0; i < 6; ++i) x[i] = static_cast<T>(gen::kInitialState[i]);
  (void)g_flight.initialize(x, settings.init_sqp_iterations);
  Outcome r;
  app::Command<T> last_command{};
  for (int n = 0; n < kScenarioTicks; ++n) {
    const bool in_fault = n >= kFaultStart && n < kFaultStart + sc.fault_ticks;
    g_fault = QpFault::None;
    if (in_fault && sc.kind == Kind::QpFailureRun) g_fault = QpFault::Failure;
    if (in_fault && sc.kind == Kind::IterationCap) g_fault = QpFault::IterationCap;
    if (in_fault && sc.kind == Kind::NonFiniteQp) g_fault = QpFault::NonFiniteData;
    if (n == kFaultStart && sc.kind == Kind::Reset) g_flight.reset();
    State z = x;
    if (in_fault && sc.kind == Kind::NanMeasurement) z[gen::kY] = std::numeric_limits<T>::quiet_NaN();
    model::Input<T> held;
    held << last_command.thrust, last_command.nozzle;
    if (n == kFaultStart && sc.kind == Kind::LostFrames) {  // the frames of fault_ticks ticks never arrive
      for (int i = 0; i < sc.fault_ticks; ++i) x = model::rk4_step<kPlantSubsteps>(x, held, p, settings.tick);
      z = x;
    }
    const std::uint64_t c0 = targets::cost_counter();
    if (n == kFaultStart && sc.kind == Kind::LostFrames) g_flight.coast(sc.fault_ticks);  // as the PIL loop does
    const app::ControlOutput<T> o = (in_fault && sc.kind == Kind::MissingMeasurement)
                                        ? g_flight.step_without_measurement()
                                        : g_flight.step(z);
    last_command = o.command;
    const std::uint64_t cost = targets::cost_counter() - c0;
    if (cost > r.cost_max) {
      r.cost_max = cost;
      r.worst_tick = n;
    }
    r.reinit_ticks += o.telemetry.reinitializing ? 1 : 0;
    const auto& v = ocp.vehicle;
    if (!(o.command.thrust >= v.thrust_min && o.command.thrust <= v.thrust_max && o.command.nozzle >= -v.nozzle_max &&
          o.command.nozzle <= v.nozzle_max)) {
      r.bounds_ok = false;
    }
    r.recovered = o.status == app::ControllerStatus::Optimal || o.status == app::ControllerStatus::SuboptimalSolve;
    model::Input<T> u;
    u << o.command.thrust, o.command.nozzle;
    x = model::rk4_step<kPlantSubsteps>(x, u, p, settings.tick);
  }
  return r;
}

}  // namespace

int main() {
  targets::board_init();
  targets::test::Harness h;
  const Scenario scenarios[] = {
      {"qp_failure_run", Kind::QpFailureRun, 15}, {"qp_iteration_cap", Kind::IterationCap, 10},
      {"qp_nonfinite", Kind::NonFiniteQp, 10},    {"nan_measurement", Kind::NanMeasurement, 10},
      {"missing_measurement", Kind::MissingMeasurement, 10},
      {"lost_frames", Kind::LostFrames, Flight::kMaxCoastTicks}, {"reset", Kind::Reset, 1},
  };
  std::uint64_t worst = 0;
  for (const Scenario& sc : scenarios) {
    const Outcome r = fly(sc);
    std::printf("fault %s: worst tick %d cost %llu (%s), %d re-initialization ticks, recovered %s\n", sc.name,
                r.worst_tick, static_cast<unsigned long long>(r.cost_max), targets::kCostUnit, r.reinit_ticks,
                r.recovered ? "yes" : "no");
    TARGET_CHECK(h, r.bounds_ok);
    TARGET_CHECK(h, r.recovered);
    if (ROCKET_TICK_COST_LIMIT > 0) TARGET_CHECK(h, r.cost_max <= static_cast<std::uint64_t>(ROCKET_TICK_COST_LIMIT));
    if (r.cost_max > worst) worst = r.cost_max;
  }
  std::printf("fault scenarios: worst tick cost %llu (%s), limit %llu\n", static_cast<unsigned long long>(worst),
              targets::kCostUnit, static_cast<unsigned long long>(ROCKET_TICK_COST_LIMIT));
  return h.finish("test_faults");
}
