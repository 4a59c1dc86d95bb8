#pragma once
// Closed-loop landing on the target itself: the flight controller against the firmware's RK4 model as
// the plant (no host), reference start, 50 Hz, until ground contact. The controller is initialized
// pre-flight (FlightController::initialize at the start state, as the PIL Initialize message does), so
// every tick is a real-time iteration. Reports the touchdown state, the pre-flight cost and the per-tick
// cost (instructions on mps2 under -icount, ns on Linux).

#include <algorithm>
#include <cstdint>

#include "firmware/app/flight_controller.hpp"
#include "firmware/generated/mission_constants.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "firmware/targets/common/board.hpp"
#include "firmware/targets/common/target_formulation.hpp"

namespace rocket::targets::test {

template <typename T>
struct LandingResult {
  bool touched_down = false;
  int ticks = 0;
  int non_optimal_ticks = 0;
  double t_touchdown = 0.0;         // [s]
  model::State<T> touchdown{};      // state at the first tick with h_low <= 0 (linear interpolation)
  std::uint64_t cost_median = 0U;   // per-tick step() cost
  std::uint64_t cost_max = 0U;
  bool bounds_ok = true;            // every command inside the actuator box
  int qp_iterations_median = 0;     // QP iterations per tick
  int qp_iterations_max = 0;
  bool preflight_ok = false;        // the pre-flight solve returned a usable plan
  std::uint64_t preflight_cost = 0U;
  int preflight_qp_iterations = 0;
};

inline constexpr int kLandingMaxTicks = 1750;  // 35 s at 50 Hz
inline constexpr int kPlantSubsteps = 10;      // RK4 substeps of the plant per tick

template <typename T, typename Dims>
LandingResult<T> run_landing(app::FlightController<T, Dims>& fc, const mpc::OcpConfig<T>& ocp,
                             std::uint32_t* costs, std::uint16_t* qp_iters /* max_ticks each */, int max_ticks) {
  const app::ControllerSettings<T> settings = target_controller_settings<T>(app::ControllerSettings<T>{}.tick);
  fc.configure(ocp, target_sqp_settings<T>(), settings, board_clock());
  const model::ModelParams<T> p = model::model_parameters(ocp.vehicle);
  model::State<T> x;
  for (int i = 0; i < 6; ++i) x[i] = static_cast<T>(gen::kInitialState[i]);
  LandingResult<T> r;
  const std::uint64_t p0 = cost_counter();
  r.preflight_ok = mpc::usable(fc.initialize(x, settings.init_sqp_iterations));
  r.preflight_cost = cost_counter() - p0;
  r.preflight_qp_iterations = fc.solver().stats().qp_iterations;
  const T dt = settings.tick;
  int n = 0;
  for (; n < max_ticks; ++n) {
    const std::uint64_t c0 = cost_counter();
    const app::ControlOutput<T> o = fc.step(x);
    const std::uint64_t c1 = cost_counter();
    costs[n] = static_cast<std::uint32_t>(c1 - c0);
    qp_iters[n] = static_cast<std::uint16_t>(o.telemetry.qp_iterations);
    if (o.status != app::ControllerStatus::Optimal) ++r.non_optimal_ticks;
    const auto& v = ocp.vehicle;
    if (!(o.command.thrust >= v.thrust_min && o.command.thrust <= v.thrust_max &&
          o.command.nozzle >= -v.nozzle_max && o.command.nozzle <= v.nozzle_max)) {
      r.bounds_ok = false;
    }
    model::Input<T> u;
    u << o.command.thrust, o.command.nozzle;
    const model::State<T> next = model::rk4_step<kPlantSubsteps>(x, u, p, dt);
    const T h0 = model::lowest_point_height(x, v);
    const T h1 = model::lowest_point_height(next, v);
    if (h1 <= T(0)) {
      const T s = h0 / (h0 - h1);  // fraction of the tick at contact
      r.touched_down = true;
      r.touchdown = x + s * (next - x);
      r.t_touchdown = (static_cast<double>(n) + static_cast<double>(s)) * static_cast<double>(dt);
      ++n;
      break;
    }
    x = next;
  }
  r.ticks = n;
  if (n > 0) {
    std::sort(costs, costs + n);
    r.cost_median = costs[n / 2];
    r.cost_max = costs[n - 1];
    std::sort(qp_iters, qp_iters + n);
    r.qp_iterations_median = qp_iters[n / 2];
    r.qp_iterations_max = qp_iters[n - 1];
  }
  return r;
}

}  // namespace rocket::targets::test
