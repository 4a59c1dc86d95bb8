// RTI refinement (SqpSettings::rti_refine_*): after the advanced step's preparation QP, a further
// Gauss-Newton iteration at the same predicted state where the QP moved the plan's near inputs by more than
// rti_refine_step. Kept, it takes the plan towards the converged solution; not kept (its QP does not converge
// within the allowance, fails, or meets non-finite data), the plan, the duals, the command and the plan's
// correction are the one-iteration preparation's bit for bit; either way the preparation stays within the
// tick's budget.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "host_sim/instances/landing_f64.hpp"
#include "tests/support/landing_solver.hpp"

namespace rocket::mpc {
namespace {

using T = double;
using Dims = LandingOcpDims;
using Solver = SqpSolver<T, Dims>;
using State = Solver::State;  // OCP state: the vehicle's state and the command in flight (mpc/ocp_model.hpp)
using Input = model::Input<T>;

constexpr auto ocp = test::landing_ocp_state;  // the OCP state of a vehicle state, no command in flight
using test::input_distance;

SqpSettings<T> settings_with_refinements(int refinements) {
  SqpSettings<T> s;
  s.rti_refine_iterations = refinements;
  return s;
}

// The converged plan at the reference start, shifted one tick: the solver before the preparation.
const Solver& shifted_plan() {
  static const std::unique_ptr<Solver> s = [] {
    auto p = std::make_unique<Solver>();
    p->configure(landing_config<T>(), settings_with_refinements(0));
    const State x0 = ocp(100, 600, 1.04, 0, 0, 0);
    p->cold_start(x0);
    EXPECT_EQ(p->solve(x0), SqpStatus::Solved);
    p->shift(0.02);
    return p;
  }();
  return *s;
}

// A predicted state off the shifted plan (a gust's worth: [2 m, -2 m, 0.05 rad, 1 m/s, -1 m/s, 0.05 rad/s]),
// where one Gauss-Newton iteration leaves the plan visibly short of the converged one.
State off_plan_prediction() { return State(shifted_plan().states()[0] + ocp(2, -2, 0.05, 1, -1, 0.05)); }

std::unique_ptr<Solver> solver_with(const SqpSettings<T>& settings) {
  auto s = std::make_unique<Solver>(shifted_plan());
  s->set_settings(settings);
  return s;
}

// [state units] largest difference of the vehicle's states over the plan
T state_distance(const Solver& a, const Solver& b) {
  T d = T(0);
  for (std::size_t k = 0; k <= Solver::Ns; ++k) {
    d = std::fmax(d, (a.states()[k] - b.states()[k]).template head<Solver::Model::NS>().cwiseAbs().maxCoeff());
  }
  return d;
}

// [fraction of the input ranges] largest input difference over the plan's first half (the nodes whose
// inputs trigger the refinement).
T near_plan_distance(const Solver::InputTrajectory& a, const Solver::InputTrajectory& b) {
  T d = T(0);
  for (std::size_t k = 0; k < Solver::Ns / 2; ++k) d = std::fmax(d, input_distance(a[k], b[k]));
  return d;
}

TEST(RtiRefinement, AKeptRefinementTakesThePlanTowardsTheConvergedSolution) {
  const State xp = off_plan_prediction();
  auto once = solver_with(settings_with_refinements(0));
  ASSERT_EQ(once->prepare(xp), SqpStatus::Solved);
  SqpSettings<T> settings = settings_with_refinements(1);
  settings.rti_refine_qp_iterations = 1000;  // the contraction alone, whatever the refinement's QP takes
  auto refined = solver_with(settings);
  ASSERT_EQ(refined->prepare(xp), SqpStatus::Solved);
  ASSERT_EQ(refined->stats().refinements, 1);
  EXPECT_EQ(refined->stats().sqp_iterations, 2);

  auto converged = solver_with(settings_with_refinements(0));
  ASSERT_EQ(converged->solve(xp), SqpStatus::Solved);
  const Input& u_star = converged->inputs()[0];
  const T cmd_once = input_distance(once->inputs()[0], u_star);
  const T cmd_refined = input_distance(refined->inputs()[0], u_star);
  // Gauss-Newton converges linearly: the second iteration must at least halve the first one's error in the
  // command (what the refinement is for), and bring the plan's states and near inputs closer.
  EXPECT_GT(near_plan_distance(once->inputs(), converged->inputs()), refined->settings().rti_refine_step);
  EXPECT_LT(cmd_refined, 0.5 * cmd_once) << "command error, one iteration " << cmd_once << ", two " << cmd_refined;
  EXPECT_LT(state_distance(*refined, *converged), state_distance(*once, *converged));
  EXPECT_LT(near_plan_distance(refined->inputs(), converged->inputs()),
            near_plan_distance(once->inputs(), converged->inputs()));
}

TEST(RtiRefinement, NoRefinementWhereThePlanHardlyMoves) {
  // The converged plan prepared at its own start, not shifted: the QP moves it by its tolerance only. (A
  // shift moves it: a thrust edge inside an interval moves that interval's thrust by up to dt / h = 7 % of
  // the range, above rti_refine_step.)
  auto s = std::make_unique<Solver>();
  s->configure(landing_config<T>(), settings_with_refinements(1));
  const State x0 = ocp(100, 600, 1.04, 0, 0, 0);
  s->cold_start(x0);
  ASSERT_EQ(s->solve(x0), SqpStatus::Solved);
  ASSERT_EQ(s->prepare(x0), SqpStatus::Solved);
  EXPECT_EQ(s->stats().refinements, 0);
  EXPECT_EQ(s->stats().refinements_discarded, 0);
  EXPECT_EQ(s->stats().sqp_iterations, 1);
}

// Injects `fault` into the second QP solve only (the refinement's).
struct SecondQpFault {
  QpFault fault = QpFault::None;
  int calls = 0;
  static QpFault next(void* context) {
    auto* self = static_cast<SecondQpFault*>(context);
    return ++self->calls == 2 ? self->fault : QpFault::None;
  }
};

void expect_same_preparation(const Solver& a, const Solver& b) {
  for (std::size_t k = 0; k <= Solver::Ns; ++k) {
    ASSERT_EQ(a.states()[k], b.states()[k]) << "node " << k;
    ASSERT_EQ(a.qp_solution().lam_lbx[k], b.qp_solution().lam_lbx[k]) << "node " << k;
    ASSERT_EQ(a.qp_solution().lam_ug[k], b.qp_solution().lam_ug[k]) << "node " << k;
    if (k < Solver::Ns) {
      ASSERT_EQ(a.inputs()[k], b.inputs()[k]) << "node " << k;
      ASSERT_EQ(a.qp_solution().pi[k], b.qp_solution().pi[k]) << "node " << k;
    }
  }
}

TEST(RtiRefinement, ARefinementNotKeptLeavesTheOneIterationPreparationBitForBit) {
  const State xp = off_plan_prediction();
  auto once = solver_with(settings_with_refinements(0));
  ASSERT_EQ(once->prepare(xp), SqpStatus::Solved);
  const State measured = State(xp + ocp(0.3, -0.2, 0.003, 0.05, -0.05, 0.003));
  auto once_fed = std::make_unique<Solver>(*once);
  ASSERT_TRUE(usable(once_fed->feedback(measured)));
  once_fed->shift(0.02);

  for (const QpFault fault : {QpFault::IterationCap, QpFault::Failure, QpFault::NonFiniteData}) {
    SCOPED_TRACE(to_string(fault));
    auto s = solver_with(settings_with_refinements(1));
    SecondQpFault hook{fault};
    s->set_fault_hook(FaultHook{&SecondQpFault::next, &hook});
    WorkBudget budget;
    budget.qp_iterations = 20;
    ASSERT_EQ(s->prepare(xp, budget), SqpStatus::Solved);
    EXPECT_EQ(hook.calls, 2);
    EXPECT_EQ(s->stats().refinements, 0);
    EXPECT_EQ(s->stats().refinements_discarded, 1);
    EXPECT_EQ(s->stats().sqp_iterations, 1);
    EXPECT_LE(s->stats().qp_iterations, s->settings().rti_refine_qp_iterations);
    EXPECT_EQ(budget.qp_iterations, 20 - s->stats().qp_iterations);  // the refinement's work stays spent
    if (fault == QpFault::IterationCap) {  // the refinement's QP ran to what was left of the allowance
      EXPECT_EQ(s->stats().qp_iterations, s->settings().rti_refine_qp_iterations);
    }
    expect_same_preparation(*once, *s);
    // The command and the corrected plan come from the restored factorization.
    s->set_fault_hook(FaultHook{});
    ASSERT_TRUE(usable(s->feedback(measured)));
    s->shift(0.02);
    expect_same_preparation(*once_fed, *s);
  }
}

TEST(RtiRefinement, TheRefinementStaysWithinTheTicksBudget) {
  const State xp = off_plan_prediction();
  auto once = solver_with(settings_with_refinements(0));
  ASSERT_EQ(once->prepare(xp), SqpStatus::Solved);
  const int first_qp = once->stats().qp_iterations;
  for (const int left_after_first : {0, 2, 3, 4}) {
    SCOPED_TRACE(left_after_first);
    SqpSettings<T> settings = settings_with_refinements(1);
    settings.rti_refine_qp_iterations = 1000;  // the budget alone limits the refinement here
    auto s = solver_with(settings);
    WorkBudget budget;
    budget.qp_iterations = first_qp + left_after_first;
    ASSERT_EQ(s->prepare(xp, budget), SqpStatus::Solved);
    EXPECT_GE(budget.qp_iterations, 0);
    EXPECT_LE(s->stats().qp_iterations, first_qp + left_after_first);
    // Fewer than the least a refinement QP needs: none is started.
    if (left_after_first < 3) {
      EXPECT_EQ(s->stats().refinements + s->stats().refinements_discarded, 0);
      expect_same_preparation(*once, *s);
    } else {
      EXPECT_EQ(s->stats().refinements + s->stats().refinements_discarded, 1);
    }
  }
}

// The flight targets' layout: the same OCP without the refinement's storage (OcpDims' RTI_REFINEMENT).
using DimsWithoutRefinement = OcpDims<Dims::horizon, Dims::substeps, Dims::nbx, Dims::ng, Dims::nr, false>;

TEST(RtiRefinement, WithoutItsStorageThePreparationNeverRefines) {
  static_assert(sizeof(SqpSolver<T, DimsWithoutRefinement>) + sizeof(qp::OcpQpIpm<T, Dims::Qp>::Gains) <=
                    sizeof(Solver),
                "the refinement's storage holds the gains (and the plan and the duals)");
  auto s = std::make_unique<SqpSolver<T, DimsWithoutRefinement>>();
  s->configure(landing_config<T>(), settings_with_refinements(1));
  const State x0 = ocp(100, 600, 1.04, 0, 0, 0);
  s->cold_start(x0);
  ASSERT_EQ(s->solve(x0), SqpStatus::Solved);
  s->shift(0.02);
  ASSERT_EQ(s->prepare(off_plan_prediction()), SqpStatus::Solved);
  EXPECT_EQ(s->stats().refinements + s->stats().refinements_discarded, 0);
  auto once = solver_with(settings_with_refinements(0));
  ASSERT_EQ(once->prepare(off_plan_prediction()), SqpStatus::Solved);
  for (std::size_t k = 0; k < Solver::Ns; ++k) ASSERT_EQ(s->inputs()[k], once->inputs()[k]) << "node " << k;
}

}  // namespace
}  // namespace rocket::mpc
