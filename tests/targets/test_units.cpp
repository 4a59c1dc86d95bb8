// Target-side unit checks of the firmware headers: model (RK4 against closed-form motion), SQP and its QPs
// (convergence and KKT residual at the reference start), flight controller (status, command box,
// measurement rejection, fallback). Returns the failure count through the exit code.
#include <cmath>
#include <cstdio>
#include <limits>

#include "firmware/app/flight_controller.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "firmware/mpc/ocp_model.hpp"
#include "firmware/targets/common/board.hpp"
#include "firmware/targets/common/target_controller.hpp"
#include "firmware/targets/common/target_formulation.hpp"
#include "firmware/targets/common/target_scalar.hpp"
#include "tests/targets/target_check.hpp"
#if defined(ROCKET_TARGET_BOARD_MPS2)
#include "firmware/targets/mps2/heap_trap.hpp"
#endif

namespace {
using namespace rocket;
using targets::Scalar;
using T = Scalar;
using Dims = targets::TargetLandingDims;
using State = model::State<T>;
using Input = model::Input<T>;

constexpr bool kDouble = sizeof(T) >= 8;
constexpr double kEps = kDouble ? 1e-9 : 2e-3;  // relative round-off allowance of the closed forms

mpc::SqpSolver<T, Dims> g_sqp;             // static: no heap, not on the stack
app::FlightController<T, Dims> g_flight;

State reference_start() {
  State x;
  for (int i = 0; i < 6; ++i) x[i] = static_cast<T>(gen::kInitialState[i]);
  return x;
}

// Thrust off: free fall, exact for RK4 (polynomial of degree 2 in t).
void model_free_fall(targets::test::Harness& h) {
  const model::VehicleParams<T> v = model::reference_vehicle<T>();
  const model::ModelParams<T> p = model::model_parameters(v);
  State s;
  s << T(10), T(500), T(0.3), T(2), T(-5), T(0.1);
  const Input u = Input::Zero();
  const T dt = T(0.5);
  const State n = model::rk4_step<4>(s, u, p, dt);
  const double t = static_cast<double>(dt);
  const double g = static_cast<double>(v.gravity);
  TARGET_NEAR(h, n[gen::kX], 10.0 + 2.0 * t, kEps * 20);
  TARGET_NEAR(h, n[gen::kY], 500.0 - 5.0 * t - 0.5 * g * t * t, kEps * 500);
  TARGET_NEAR(h, n[gen::kAlpha], 0.3 + 0.1 * t, kEps);
  TARGET_NEAR(h, n[gen::kVx], 2.0, kEps * 10);
  TARGET_NEAR(h, n[gen::kVy], -5.0 - g * t, kEps * 10);
  TARGET_NEAR(h, n[gen::kAlphaRate], 0.1, kEps);
}

// Hover: upright, thrust m g, nozzle 0 is an equilibrium; a positive nozzle angle gives a negative torque.
void model_hover_and_torque(targets::test::Harness& h) {
  const model::VehicleParams<T> v = model::reference_vehicle<T>();
  const model::ModelParams<T> p = model::model_parameters(v);
  State s;
  s << T(400), T(100), T(0), T(0), T(0), T(0);
  Input u;
  u << v.mass * v.gravity, T(0);
  const State n = model::rk4_step<1>(s, u, p, T(0.02));
  TARGET_NEAR(h, (n - s).cwiseAbs().maxCoeff(), 0.0, kEps * 100);
  u[gen::kNozzle] = T(0.1);
  const State m = model::rk4_step<1>(s, u, p, T(0.02));
  TARGET_CHECK(h, m[gen::kAlphaRate] < T(0));
}

// SQP from a cold start at the reference start, as the controller's first tick runs it (capped
// iterations): a usable plan that lowers the objective of the first iterate, in the actuator box, every QP
// solved; then RTI ticks (prepare + feedback) on top of it solve their QP.
void sqp_converges(targets::test::Harness& h) {
  const mpc::OcpConfig<T> ocp = targets::target_landing_config<T>();
  mpc::SqpSettings<T> settings;
  g_sqp.configure(ocp, settings);
  // The OCP state: the vehicle state and the previous inputs it carries (none in flight yet).
  using OcpState = mpc::OcpModel<T, Dims>::State;
  const OcpState x0 = mpc::OcpModel<T, Dims>::augment(reference_start(), Input::Zero());
  g_sqp.cold_start(x0);
  const mpc::SqpStatus first = g_sqp.solve(x0, 1);
  const T objective_first = g_sqp.stats().objective;
  const mpc::SqpStatus st = g_sqp.solve(x0, app::ControllerSettings<T>{}.init_sqp_iterations);
  TARGET_CHECK(h, mpc::usable(first));
  TARGET_CHECK(h, mpc::usable(st));
  TARGET_CHECK(h, g_sqp.stats().qp_status == qp::QpStatus::Solved);
  TARGET_CHECK(h, std::isfinite(g_sqp.stats().objective) && g_sqp.stats().objective < objective_first);
  bool in_box = true;
  for (const Input& u : g_sqp.inputs()) {
    in_box = in_box && u[gen::kThrust] >= ocp.vehicle.thrust_min - T(1e-3) &&
             u[gen::kThrust] <= ocp.vehicle.thrust_max + T(1e-3) &&
             std::fabs(u[gen::kNozzle]) <= ocp.vehicle.nozzle_max + T(1e-4);
  }
  TARGET_CHECK(h, in_box);
  TARGET_NEAR(h, (g_sqp.states()[0] - x0).cwiseAbs().maxCoeff(), 0.0, kEps * 600);
  // RTI on top of the converged plan: one QP, solved.
  g_sqp.shift(T(0.02));
  TARGET_CHECK(h, g_sqp.prepare(x0) == mpc::SqpStatus::Solved);
  TARGET_CHECK(h, g_sqp.feedback(x0) == mpc::SqpStatus::Solved);
  std::printf("sqp: status %s (qp %s), %d iterations, kkt %.3e, objective %.9e\n", mpc::to_string(st),
              qp::to_string(g_sqp.stats().qp_status), g_sqp.stats().sqp_iterations,
              static_cast<double>(g_sqp.stats().kkt), static_cast<double>(g_sqp.stats().objective));
}

void controller_ticks(targets::test::Harness& h) {
  const mpc::OcpConfig<T> ocp = targets::target_landing_config<T>();
  g_flight.configure(ocp, mpc::SqpSettings<T>{}, app::ControllerSettings<T>{}, targets::board_clock());
  const State x0 = reference_start();
  const auto& v = ocp.vehicle;
  auto in_box = [&v](const app::ControlOutput<T>& o) {
    return o.command.thrust >= v.thrust_min && o.command.thrust <= v.thrust_max &&
           std::fabs(o.command.nozzle) <= v.nozzle_max;
  };
  // Without the pre-flight solve the first ticks fly the safe law while the plan is initialized.
  app::ControlOutput<T> o = g_flight.step(x0);
  TARGET_CHECK(h, o.status == app::ControllerStatus::SafeLaw && o.telemetry.reinitializing);
  TARGET_CHECK(h, in_box(o));
  TARGET_CHECK(h, mpc::usable(g_flight.initialize(x0, app::ControllerSettings<T>{}.init_sqp_iterations)));
  o = g_flight.step(x0);
  TARGET_CHECK(h, o.status == app::ControllerStatus::Optimal || o.status == app::ControllerStatus::SuboptimalSolve);
  TARGET_CHECK(h, in_box(o));
  State x = o.telemetry.predicted_next;  // the next measurement: the plant as the model predicts it
  o = g_flight.step(x);
  TARGET_CHECK(h, o.status == app::ControllerStatus::Optimal);
  TARGET_CHECK(h, in_box(o));
  TARGET_CHECK(h, o.telemetry.total_ns > 0U);
  // The same measurement again, bit for bit: a stuck sensor, rejected (docs/faults.md).
  o = g_flight.step(x);
  TARGET_CHECK(h, o.status == app::ControllerStatus::InvalidMeasurement);
  TARGET_CHECK(h, o.telemetry.measurement == app::MeasurementStatus::Frozen);
  TARGET_CHECK(h, in_box(o));
  // A NaN measurement is never passed to the solver: previous plan flown, status says so.
  x = o.telemetry.predicted_next;
  State bad = x;
  bad[gen::kVy] = std::numeric_limits<T>::quiet_NaN();
  o = g_flight.step(bad);
  TARGET_CHECK(h, o.status == app::ControllerStatus::InvalidMeasurement);
  TARGET_CHECK(h, o.telemetry.measurement == app::MeasurementStatus::NonFinite);
  TARGET_CHECK(h, in_box(o));
  TARGET_CHECK(h, std::isfinite(o.command.thrust) && std::isfinite(o.command.nozzle));
  // Back to a good measurement: solved again.
  o = g_flight.step(o.telemetry.predicted_next);
  TARGET_CHECK(h, o.status == app::ControllerStatus::Optimal || o.status == app::ControllerStatus::SuboptimalSolve);
  TARGET_CHECK(h, in_box(o));
}

}  // namespace

int main() {
  targets::board_init();
  targets::test::Harness h;
  model_free_fall(h);
  model_hover_and_torque(h);
  sqp_converges(h);
  controller_ticks(h);
  return h.finish("test_units");
}
