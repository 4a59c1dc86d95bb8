// Full-mode SQP: convergence to the KKT tolerance from cold starts at states along the reference descent,
// and the real-time iteration tracking the converged solution along the same trajectory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "host_sim/instances/landing_f64.hpp"
#include "tests/support/envelope_starts.hpp"
#include "tests/support/landing_solver.hpp"

namespace rocket::mpc {
namespace {

using T = double;
using Dims = LandingOcpDims;
using Solver = SqpSolver<T, Dims>;

struct Sample {
  T t;                   // [s] time along the reference descent
  Solver::State x;       // OCP state at t: the vehicle's state and the command in flight (mpc/ocp_model.hpp)
  model::Input<T> u_rti; // RTI command at t
  Solver::StateTrajectory xs;  // RTI plan at t (warm start)
  Solver::InputTrajectory us;
};

// Closed loop of the RTI scheme against the model (20 RK4 substeps per 20 ms tick) from the reference
// start; records the samples at the requested times.
std::vector<Sample> reference_descent(const std::vector<T>& times) {
  const OcpConfig<T> cfg = landing_config<T>();
  const auto p = model::model_parameters(cfg.vehicle);
  auto rti = std::make_unique<Solver>();
  // The undamped real-time iteration (no proximal term, SqpSettings::rti_input_prox): the tracking test below
  // measures its contraction onto the moving solution; the damping slows that contraction on purpose.
  SqpSettings<T> undamped;
  undamped.rti_input_prox.fill(T(0));
  rti->configure(cfg, undamped);
  model::State<T> s;
  s << 100, 600, 1.04, 0, 0, 0;
  model::Input<T> in_flight = model::Input<T>::Zero();  // nothing commanded before the first tick
  rti->cold_start(Solver::Model::augment(s, in_flight));
  (void)rti->solve(Solver::Model::augment(s, in_flight), 30);
  std::vector<Sample> out;
  const T dt = 0.02;
  for (int tick = 0; tick < 1500 && out.size() < times.size(); ++tick) {
    if (tick > 0) rti->shift(dt);
    const Solver::State x = Solver::Model::augment(s, in_flight);
    EXPECT_TRUE(usable(rti->prepare(x)));
    EXPECT_TRUE(usable(rti->feedback(x)));
    const model::Input<T> u = rti->inputs()[0];
    if (std::fabs(static_cast<T>(tick) * dt - times[out.size()]) < 0.5 * dt) {
      out.push_back({static_cast<T>(tick) * dt, x, u, rti->states(), rti->inputs()});
    }
    s = model::rk4_step<20>(s, u, p, dt);
    in_flight = u;
  }
  return out;
}

T input_difference(const model::Input<T>& a, const model::Input<T>& b, const OcpConfig<T>& c) {
  return test::input_distance(a, b, c.vehicle);
}

class FullSqp : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { samples_ = new std::vector<Sample>(reference_descent({10, 14, 18, 22, 26})); }
  static void TearDownTestSuite() {
    delete samples_;
    samples_ = nullptr;
  }
  static std::vector<Sample>* samples_;
};

std::vector<Sample>* FullSqp::samples_ = nullptr;

TEST_F(FullSqp, ColdStartsAlongTheDescentConvergeToTheKktTolerance) {
  ASSERT_EQ(samples_->size(), 5u);
  const OcpConfig<T> cfg = landing_config<T>();
  auto full = std::make_unique<Solver>();
  for (const Sample& s : *samples_) {
    full->configure(cfg, SqpSettings<T>{});
    full->cold_start(s.x);
    EXPECT_EQ(full->solve(s.x, 50), SqpStatus::Solved) << "t = " << s.t << ": kkt " << full->stats().kkt;
    EXPECT_LE(full->stats().kkt, SqpSettings<T>{}.kkt_tolerance) << "t = " << s.t;
    EXPECT_TRUE(full->inputs()[0].allFinite());
  }
}

TEST_F(FullSqp, ColdAndWarmStartsReachTheSameSolution) {
  const OcpConfig<T> cfg = landing_config<T>();
  auto cold = std::make_unique<Solver>();
  auto warm = std::make_unique<Solver>();
  // Solved 10x tighter than the default KKT tolerance. Where the plan has touched down (y_k <= 0: the vehicle
  // held on the soft floor) the thrust is determined only weakly: its curvature there is R = 1e-4 per N^2
  // (an alternating node-to-node change moves no state to first order), so a stationarity residual
  // r = kkt * scale (scale ~1e3: the multipliers) moves it by r / R ~ 1e-2 N, 1.7e-5 of the range (two
  // points at KKT 1e-9 of the same solution differ there by up to 7.8e-6). There only the nozzle is
  // compared; in flight (y_k > 0) both inputs.
  SqpSettings<T> tight;
  tight.kkt_tolerance = 1e-9;
  for (const Sample& s : *samples_) {
    cold->configure(cfg, tight);
    cold->cold_start(s.x);
    ASSERT_EQ(cold->solve(s.x, 50), SqpStatus::Solved) << "t = " << s.t;
    warm->configure(cfg, tight);
    warm->set_iterate(s.xs, s.us);
    const SqpStatus warm_status = warm->solve(s.x, 200);
    ASSERT_EQ(warm_status, SqpStatus::Solved) << "t = " << s.t << ": kkt " << warm->stats().kkt;
    for (std::size_t k = 0; k < static_cast<std::size_t>(Dims::horizon); ++k) {
      const model::Input<T>& uc = cold->inputs()[k];
      model::Input<T> uw = warm->inputs()[k];
      const bool in_flight = cold->states()[k][gen::kY] > 0;
      if (!in_flight) uw[0] = uc[0];
      EXPECT_LE(input_difference(uc, uw, cfg), 1e-6) << "t = " << s.t << ", k = " << k;
    }
    EXPECT_NEAR(cold->stats().objective, warm->stats().objective, 1e-8 * std::fabs(cold->stats().objective));
  }
}

// Early in the descent (full thrust, large multipliers on the attitude and cone constraints) the
// converged solution needs Newton steps: from the RTI plan, Gauss-Newton alone stalled at KKT 1e-3..1e-7
// after 200 iterations, and so did the exact Hessian projected stage-wise onto the PD cone.
TEST(FullSqpEarlyDescent, ConvergesFromTheRtiPlanWithTheExactHessian) {
  const std::vector<Sample> samples = reference_descent({1, 3, 6});
  ASSERT_EQ(samples.size(), 3u);
  const OcpConfig<T> cfg = landing_config<T>();
  auto full = std::make_unique<Solver>();
  for (const Sample& s : samples) {
    full->configure(cfg, SqpSettings<T>{});
    full->set_iterate(s.xs, s.us);
    EXPECT_EQ(full->solve(s.x, 200), SqpStatus::Solved) << "t = " << s.t << ": kkt " << full->stats().kkt;
    EXPECT_LE(full->stats().kkt, SqpSettings<T>{}.kkt_tolerance) << "t = " << s.t;
    EXPECT_LT(full->stats().max_defect, 1e-6) << "t = " << s.t;
  }
}

// The real-time iteration tracks the converged solution. While the solution still moves fast (the sample at 10 s, in
// the descent) the real-time iterate lags it by one Gauss-Newton step per tick:
// half a percent of the input range is allowed (measured <= 1.6e-3 at 10 s). Once it has settled, the RTI
// iterate has contracted onto the solution, up to its QP tolerance (SqpSettings::rti_qp_tolerance): 100 times
// that is allowed.
TEST_F(FullSqp, RealTimeIterationTracksTheConvergedSolution) {
  const OcpConfig<T> cfg = landing_config<T>();
  auto full = std::make_unique<Solver>();
  for (const Sample& s : *samples_) {
    full->configure(cfg, SqpSettings<T>{});
    full->cold_start(s.x);
    ASSERT_EQ(full->solve(s.x, 50), SqpStatus::Solved) << "t = " << s.t;
    const T du = input_difference(s.u_rti, full->inputs()[0], cfg);
    const bool settled = s.t >= 12.0;  // [s]
    EXPECT_LE(du, settled ? 100 * SqpSettings<T>{}.rti_qp_tolerance : 5e-3) << "t = " << s.t;
  }
}

// Cold starts across the landing envelope (the starts of the closed-loop envelope test and the
// reference start), full mode from the cold guess, 200 SQP iterations: every one reaches the 1e-8 KKT
// tolerance. Measured 2026-12-15 (Release and sanitizer builds, identical): 2 to 183 iterations
// (random_1: 183). Before the IPM's inertia correction and the Gauss-Newton retry 8 of the 13 converged,
// before the cost-scaled shift 5. On a wider set the full mode still fails at some starts: the current figure
// of bench/full_sqp_cold_starts is in docs/figures.md, "Full-mode SQP from cold starts" (docs/design.md,
// "The SQP").
TEST(FullSqpEnvelope, ColdStartsReachTheKktToleranceAtEveryEnvelopeStart) {
  std::vector<test::EnvelopeStart> starts = test::envelope_starts();
  starts.push_back({"reference", test::envelope_state(100, 600, 1.04, 0, 0, 0)});
  const OcpConfig<T> cfg = landing_config<T>();
  auto full = std::make_unique<Solver>();
  for (const test::EnvelopeStart& start : starts) {
    full->configure(cfg, SqpSettings<T>{});
    const Solver::State x0 = Solver::Model::augment(start.state, model::Input<T>::Zero());
    full->cold_start(x0);
    const SqpStatus status = full->solve(x0, 200);
    const SqpStats<T>& st = full->stats();
    std::printf("%-30s %-18s %3d iterations, KKT %.2e\n", start.name.c_str(), to_string(status), st.sqp_iterations,
                static_cast<double>(st.kkt));
    EXPECT_EQ(status, SqpStatus::Solved) << start.name << ": KKT " << st.kkt;
    EXPECT_LE(st.kkt, SqpSettings<T>{}.kkt_tolerance) << start.name;
    for (std::size_t k = 0; k < static_cast<std::size_t>(Dims::horizon); ++k) {
      EXPECT_TRUE(full->inputs()[k].allFinite()) << start.name;
      EXPECT_TRUE(full->states()[k + 1].allFinite()) << start.name;
    }
  }
}

// A cold start (random envelope point seed7_84 of bench/full_sqp_cold_starts, rounded) where the exact-Hessian
// step is no descent direction of the merit: the line search used to take it at a step of 2^-20, accepted only
// by the merit's round-off allowance, and repeat the same iteration (stopped at KKT 1.4e-6 after 200). The
// allowance now applies only where the model predicts no more than round-off, so the iteration falls back to
// the Gauss-Newton step and converges (142 iterations).
TEST(FullSqpEnvelope, NoStepIsTakenOnTheMeritsRoundOffAllowanceAlone) {
  const Solver::State x0 =
      Solver::Model::augment(test::envelope_state(262.17, 772.99, 0.158, -0.87, -28.01, 0.075), model::Input<T>::Zero());
  auto full = std::make_unique<Solver>();
  full->configure(landing_config<T>(), SqpSettings<T>{});
  full->cold_start(x0);
  const SqpStatus status = full->solve(x0, 200);
  EXPECT_EQ(status, SqpStatus::Solved) << "KKT " << full->stats().kkt << " after " << full->stats().sqp_iterations;
}

// A cold start (random envelope point seed7_1 of bench/full_sqp_cold_starts, rounded) whose QPs stop, in their own
// scaling, with a braking-chord slack whose multiplier is off its penalty (nu s = 2.5e-5 against soft_l1 = 1e6):
// every QP then returns the same point and the SQP's KKT residual stays at 1.8e-7. Solving the QPs tighter once
// the residual stalls (SqpSettings::kkt_stall_ratio) converges it; with that off it stays (printed below).
TEST(FullSqpEnvelope, QpsAreSolvedTighterWhereTheKktResidualStalls) {
  const Solver::State x0 =
      Solver::Model::augment(test::envelope_state(322.31, 796.62, 1.011, 8.38, -18.97, 0.024), model::Input<T>::Zero());
  auto full = std::make_unique<Solver>();
  full->configure(landing_config<T>(), SqpSettings<T>{});
  full->cold_start(x0);
  const SqpStatus status = full->solve(x0, 200);
  EXPECT_EQ(status, SqpStatus::Solved) << "KKT " << full->stats().kkt << " after " << full->stats().sqp_iterations;

  SqpSettings<T> off;
  off.stalled_qp_tolerance = off.full_qp_tolerance;  // never tighter than the inexact-SQP rule
  full->configure(landing_config<T>(), off);
  full->cold_start(x0);
  const SqpStatus off_status = full->solve(x0, 200);
  std::printf("without tightening: %s after %d iterations, KKT %.2e\n", to_string(off_status),
              full->stats().sqp_iterations, static_cast<double>(full->stats().kkt));
  EXPECT_NE(off_status, SqpStatus::Solved);
}

// Cold starts (random envelope points seed7_38 and seed7_82 of bench/full_sqp_cold_starts, rounded) that end
// in the flat valley of the thrust: the full step along it raises the dynamics' defects (their curvature), the
// L1 merit rejects it and the line search creeps at small steps. With the line search's second-order corrections
// 61 and 68 iterations, without 169 and 134 (both printed below).
// Off (max_second_order_corrections = 0), none is tried.
TEST(FullSqpEnvelope, SecondOrderCorrectionsTakeTheFullStepsTheMeritRejects) {
  const std::vector<test::EnvelopeStart> starts = {
      {"seed7_38", test::envelope_state(517.89, 957.75, -0.750, 14.59, -10.78, -0.012)},
      {"seed7_82", test::envelope_state(393.53, 894.71, -0.604, 12.83, -0.70, -0.152)}};
  auto full = std::make_unique<Solver>();
  for (const test::EnvelopeStart& start : starts) {
    const Solver::State x0 = Solver::Model::augment(start.state, model::Input<T>::Zero());
    full->configure(landing_config<T>(), SqpSettings<T>{});
    full->cold_start(x0);
    const SqpStatus status = full->solve(x0, 200);
    const SqpStats<T>& st = full->stats();
    std::printf("%-10s %-18s %3d iterations, KKT %.2e, second-order corrections %d of %d accepted\n",
                start.name.c_str(), to_string(status), st.sqp_iterations, static_cast<double>(st.kkt),
                st.second_order_accepted, st.second_order_corrections);
    EXPECT_EQ(status, SqpStatus::Solved) << start.name << ": KKT " << st.kkt;
    EXPECT_GT(st.second_order_accepted, 0) << start.name;

    SqpSettings<T> off;
    off.max_second_order_corrections = 0;
    full->configure(landing_config<T>(), off);
    full->cold_start(x0);
    const SqpStatus off_status = full->solve(x0, 200);
    std::printf("%-10s without corrections: %-18s %3d iterations, KKT %.2e\n", start.name.c_str(), to_string(off_status),
                full->stats().sqp_iterations, static_cast<double>(full->stats().kkt));
    EXPECT_EQ(full->stats().second_order_corrections, 0) << start.name;
  }
}

// The braking chord (vy >= -(0.0891 y + 20.7), meeting the sink rate 0.6 y + 0.3 at 39.9 m; no upper chord): the SQP
// converges, and at its solution each node's row 0 holds the piece of the node's height (the QP's linearization
// point is the solution), the nodes above the junction the chord and those below the sink rate.
TEST(FullSqpDescentRow, EachNodeHoldsThePieceOfItsHeightAtTheSolution) {
  OcpConfig<T> cfg = landing_config<T>();
  cfg.sink_rate_gain = T(0.6);
  cfg.braking_gain = T(0.0891);
  cfg.braking_min = T(20.7);
  cfg.braking_upper_gain = T(0);
  auto sqp = std::make_unique<Solver>();
  sqp->configure(cfg, SqpSettings<T>{});
  model::State<T> s;
  s << 400, 60, 0, 0, -25, 0;  // [m, m, rad, m/s, m/s, rad/s] above the pad; the plan crosses the junction height
  const Solver::State x0 = Solver::Model::augment(s, model::Input<T>::Zero());
  sqp->cold_start(x0);
  ASSERT_EQ(sqp->solve(x0, 200), SqpStatus::Solved);
  int above = 0, below = 0;
  for (int k = 1; k <= Dims::horizon; ++k) {
    const auto sk = static_cast<std::size_t>(k);
    const T y = sqp->states()[sk][gen::kY];
    const DescentPiece p = descent_piece_at(cfg, y);
    (p == DescentPiece::Braking ? above : below) += 1;
    const DescentRow<T> r = descent_row(cfg, p);
    EXPECT_EQ(sqp->qp_data().C[sk](0, gen::kY), r.gain) << "node " << k << " y " << y;
    EXPECT_EQ(sqp->qp_data().lg[sk][0], -r.min) << "node " << k << " y " << y;
  }
  EXPECT_GT(above, 0);
  EXPECT_GT(below, 0);
}

}  // namespace
}  // namespace rocket::mpc
