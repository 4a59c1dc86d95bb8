// Advanced-step real-time iteration (SqpSolver, RtiScheme::AdvancedStep): the feedback is the first-order
// correction of the QP prepared at the predicted state, exact at the predicted state, accurate to first order
// near it, and a QP at the measurement (the fallback) outside settings.feedback_trust. Work budget of the QP.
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

// The converged plan at x0, shifted one tick and prepared at the plan's own next state.
std::unique_ptr<Solver> prepared_at(const State& x0) {
  auto p = std::make_unique<Solver>();
  // The prepared and the fallback QPs solved tightly: the comparisons below are between first-order
  // predictions and QP solutions, not between two solves' tolerances (rti_qp_tolerance = 1e-6 moves the
  // inputs by ~1e-5 of their ranges, the default 3e-5 by more).
  SqpSettings<T> settings;
  settings.rti_qp_tolerance = T(1e-10);
  p->configure(landing_config<T>(), settings);
  p->cold_start(x0);
  EXPECT_EQ(p->solve(x0), SqpStatus::Solved);
  p->shift(0.02);
  EXPECT_TRUE(usable(p->prepare(p->states()[0])));
  return p;
}

// The plan prepared at the reference start.
struct Prepared : ::testing::Test {
  static const Solver& prepared() {
    static const std::unique_ptr<Solver> s = prepared_at(ocp(100, 600, 1.04, 0, 0, 0));
    return *s;
  }
  // The QP solved at x around the prepared linearization of base (the fallback path, forced by a zero trust
  // region).
  static Input qp_at(const State& x, const Solver& base = prepared()) {
    auto s = std::make_unique<Solver>(base);
    SqpSettings<T> settings = s->settings();
    settings.feedback_trust.fill(T(0));
    s->set_settings(settings);
    EXPECT_TRUE(usable(s->feedback(x)));
    EXPECT_TRUE(s->stats().feedback_qp);
    return s->inputs()[0];
  }
  static Input tangential_at(const State& x, const Solver& base = prepared()) {
    auto s = std::make_unique<Solver>(base);
    EXPECT_TRUE(usable(s->feedback(x)));
    EXPECT_FALSE(s->stats().feedback_qp);
    EXPECT_EQ(s->stats().qp_iterations, base.stats().qp_iterations);  // no QP of its own
    return s->inputs()[0];
  }
  // [N, rad] -> relative to the input ranges
  static T input_distance(const Input& a, const Input& b) { return test::input_distance(a, b); }
};

TEST_F(Prepared, FeedbackAtThePredictedStateIsThePreparedSolutionBitForBit) {
  const State x_hat = prepared().predicted_state();
  const Input u = tangential_at(x_hat);
  EXPECT_EQ(u[0], prepared().inputs()[0][0]);
  EXPECT_EQ(u[1], prepared().inputs()[0][1]);
}

TEST_F(Prepared, FeedbackIsTheQpSolutionToFirstOrder) {
  // Mid descent (the reference landing at t = 10 s, with its command in flight): thrust and nozzle inside their
  // bounds over the first nodes. At the reference start the plan's thrust approaches its upper bound over a node
  // (the thrust-rate weight: 599.96 N, then 600 N with a vanishing multiplier), a degenerate vertex where the
  // solution is not differentiable and any direction's error grows linearly from zero.
  model::State<T> mid;
  mid << 342.2235, 292.6400, -0.3049, 17.8067, -46.7733, -0.1073;  // [m, m, rad, m/s, m/s, rad/s]
  const std::unique_ptr<Solver> base = prepared_at(Solver::Model::augment(mid, Input(443.81, -0.02937)));
  const State x_hat = base->predicted_state();
  // Lateral and attitude: a direction that leaves the descent-rate row's activity alone (a vertical one of this
  // size changes it).
  const State direction = ocp(0.2, 0.0, 0.002, 0.05, 0.0, 0.002);  // [m, m, rad, m/s, m/s, rad/s]
  const Input u_star = base->inputs()[0];
  const T change = input_distance(qp_at(x_hat + direction, *base), u_star);
  // The perturbation moves the QP's solution by far more than two tight solves of one problem disagree.
  ASSERT_GT(change, 1e-4);
  // The fallback QP is the prepared QP at another x0, and a QP's solution is piecewise affine in x0: while no
  // row changes activity the first-order correction is that solution, up to the barrier's smoothing and the
  // solves' tolerance (scaled residuals 1e-10). An active-set change or a wrong gain leaves an error of the order
  // of the change itself (a vertical step of 0.05 m/s: 0.56 of the change); 1e-6 of it stands between the two.
  const T err1 = input_distance(tangential_at(x_hat + direction, *base), qp_at(x_hat + direction, *base));
  const T err_half =
      input_distance(tangential_at(x_hat + 0.5 * direction, *base), qp_at(x_hat + 0.5 * direction, *base));
  EXPECT_LT(err1, 1e-6 * change);
  EXPECT_LT(err_half, 1e-6 * change);
  RecordProperty("relative_change", std::to_string(change));
  RecordProperty("relative_error", std::to_string(err1));
}

TEST_F(Prepared, OutsideTheTrustRegionFeedbackSolvesTheQpAtTheMeasurement) {
  const State x_hat = prepared().predicted_state();
  State far = x_hat;
  far[gen::kX] += 2 * prepared().settings().feedback_trust[gen::kX];
  auto s = std::make_unique<Solver>(prepared());
  EXPECT_TRUE(usable(s->feedback(far)));
  EXPECT_TRUE(s->stats().feedback_qp);
  EXPECT_GT(s->stats().qp_iterations, 0);
  EXPECT_EQ(s->states()[0], far);
}

TEST_F(Prepared, TheCorrectionOfTheWholePlanFollowsTheGainsAndKeepsTheInputsInTheBox) {
  const State x_hat = prepared().predicted_state();
  const State dx = ocp(1.0, -1.0, 0.02, 0.5, -0.5, 0.05);
  auto s = std::make_unique<Solver>(prepared());
  ASSERT_TRUE(usable(s->feedback(x_hat + dx)));
  s->apply_feedback_correction();
  const auto& v = landing_config<T>().vehicle;
  for (const Input& u : s->inputs()) {
    EXPECT_GE(u[0], v.thrust_min);
    EXPECT_LE(u[0], v.thrust_max);
    EXPECT_LE(std::fabs(u[1]), v.nozzle_max);
  }
  EXPECT_EQ(s->states()[0], State(x_hat + dx));
  // Node 1 moved by the linearized dynamics of the correction (A_0 dx + B_0 du_0 of the prepared QP).
  const auto& d = prepared().qp_data();
  const Input du0 = s->inputs()[0] - prepared().inputs()[0];
  const State expected = prepared().states()[1] + d.A[0] * dx + d.B[0] * du0;
  EXPECT_LT((s->states()[1] - expected).cwiseAbs().maxCoeff(), 1e-6);
}

// With the RTI's proximal term (SqpSettings::rti_input_prox) the fallback QP at the measurement keeps the
// prepared QP's term, centred at the plan it was linearized at: at the predicted state it returns the prepared
// solution again (to the QP's tolerance). A term re-centred at the prepared solution moved it by ~1e-2.
TEST(PreparedWithProx, TheFallbackQpSolvesThePreparedProblem) {
  auto s = std::make_unique<Solver>();
  SqpSettings<T> settings;
  settings.rti_input_prox = {T(0), T(1e4)};
  settings.rti_qp_tolerance = T(1e-6);  // the bound below is two decades from the tolerance's effect
  s->configure(landing_config<T>(), settings);
  const State x0 = ocp(100, 600, 1.04, 0, 0, 0);
  s->cold_start(x0);
  ASSERT_TRUE(usable(s->solve(x0, 30)));
  s->shift(0.02);
  ASSERT_TRUE(usable(s->prepare(s->states()[0])));
  const Input prepared_u0 = s->inputs()[0];
  settings.feedback_trust.fill(T(-1));  // force the QP at the measurement (even at dx = 0)
  s->set_settings(settings);
  ASSERT_TRUE(usable(s->feedback(s->predicted_state())));
  ASSERT_TRUE(s->stats().feedback_qp);
  const auto& v = landing_config<T>().vehicle;
  // Two solves of one QP, each stopped at scaled KKT residuals of rti_qp_tolerance = 1e-6, agree to about that
  // tolerance times the QP's conditioning; the defect guarded against (the term re-centred at the prepared
  // solution) moved u_0 by ~1e-2 of the input ranges. 1e-4 sits two decades from each: a conditioning of up
  // to 100 passes, that defect fails by 100 x.
  EXPECT_LE(std::fabs(s->inputs()[0][1] - prepared_u0[1]) / (2 * v.nozzle_max), 1e-4);
  EXPECT_LE(std::fabs(s->inputs()[0][0] - prepared_u0[0]) / (v.thrust_max - v.thrust_min), 1e-4);
}

TEST_F(Prepared, TheQpTakesItsIterationsFromTheBudgetAndStopsWhenItIsEmpty) {
  auto s = std::make_unique<Solver>(prepared());
  s->shift(0.02);
  WorkBudget b;
  b.qp_iterations = 2;
  const SqpStatus st = s->prepare(s->states()[0], b);
  EXPECT_TRUE(st == SqpStatus::QpMaxIterations || st == SqpStatus::Solved) << to_string(st);
  EXPECT_LE(s->stats().qp_iterations, 2);
  EXPECT_EQ(b.qp_iterations, 2 - s->stats().qp_iterations);
}

}  // namespace
}  // namespace rocket::mpc
