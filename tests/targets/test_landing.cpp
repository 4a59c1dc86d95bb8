// Target-side closed-loop landing: the flight controller of the target formulation lands the reference
// start against the firmware RK4 model; checks the touchdown against the mission's tolerances and prints
// the per-tick cost (median, max) and the touchdown state at full precision.
#include <cmath>
#include <cstdio>

#include "firmware/targets/common/target_controller.hpp"
#include "tests/targets/landing_run.hpp"
#include "firmware/targets/common/target_scalar.hpp"
#include "tests/targets/target_check.hpp"
#if defined(ROCKET_TARGET_BOARD_MPS2)
#include "firmware/targets/mps2/heap_trap.hpp"
#endif

namespace {
using rocket::targets::Scalar;
using Flight = rocket::app::FlightController<Scalar, rocket::targets::TargetLandingDims>;
Flight g_flight;                                                  // static: no heap, not on the stack
std::uint32_t g_costs[rocket::targets::test::kLandingMaxTicks];  // per-tick cost
std::uint16_t g_qp_iters[rocket::targets::test::kLandingMaxTicks];
}  // namespace

int main() {
  using namespace rocket;
  targets::board_init();
  targets::test::Harness h;
  const mpc::OcpConfig<Scalar> ocp = targets::target_landing_config<Scalar>();
  const auto r = targets::test::run_landing(g_flight, ocp, g_costs, g_qp_iters, targets::test::kLandingMaxTicks);
  const auto& td = gen::kTouchdown;
  TARGET_CHECK(h, r.preflight_ok);
  TARGET_CHECK(h, r.touched_down);
  TARGET_CHECK(h, r.bounds_ok);
  TARGET_CHECK(h, r.t_touchdown <= td.t_max);
  TARGET_NEAR(h, r.touchdown[gen::kX], gen::kTargetX, td.x_err);
  TARGET_NEAR(h, r.touchdown[gen::kVx], 0.0, td.vx);
  TARGET_NEAR(h, r.touchdown[gen::kVy], 0.0, td.vy);
  TARGET_NEAR(h, r.touchdown[gen::kAlpha], 0.0, td.alpha);
  TARGET_NEAR(h, r.touchdown[gen::kAlphaRate], 0.0, td.alpha_rate);
  std::printf("landing %s N=%d board=%s: %d ticks, touchdown t=%.6f, %d non-optimal ticks\n", targets::kScalarName,
              targets::kTargetHorizon, targets::kBoardName, r.ticks, r.t_touchdown, r.non_optimal_ticks);
  std::printf("touchdown state: %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<double>(r.touchdown[0]),
              static_cast<double>(r.touchdown[1]), static_cast<double>(r.touchdown[2]),
              static_cast<double>(r.touchdown[3]), static_cast<double>(r.touchdown[4]),
              static_cast<double>(r.touchdown[5]));
  std::printf("cost per tick (%s): median %llu max %llu\n", targets::kCostUnit,
              static_cast<unsigned long long>(r.cost_median), static_cast<unsigned long long>(r.cost_max));
  std::printf("pre-flight solve (%s): %llu, %d QP iterations\n", targets::kCostUnit,
              static_cast<unsigned long long>(r.preflight_cost), r.preflight_qp_iterations);
#if defined(ROCKET_STACK_BUDGET)
  const std::uint32_t stack = targets::stack_used();
  std::printf("stack high-water mark: %u bytes (budget %u)\n", static_cast<unsigned>(stack),
              static_cast<unsigned>(ROCKET_STACK_BUDGET));
  TARGET_CHECK(h, stack <= ROCKET_STACK_BUDGET);
#endif
  std::printf("QP iterations per tick: median %d max %d\n", r.qp_iterations_median, r.qp_iterations_max);
  return h.finish("test_landing");
}
