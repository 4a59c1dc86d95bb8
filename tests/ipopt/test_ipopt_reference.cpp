// The Ipopt reference of the landing OCP: exact derivatives (Ipopt's own second-order derivative checker),
// the TNLP objective is mpc::nlp_objective, Ipopt's optimality test evaluated at a given point, and Ipopt and
// the firmware SQP agree at fixed states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "firmware/mpc/ocp_qp_builder.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "host_sim/ipopt/derivative_check.hpp"
#include "host_sim/ipopt/ipopt_options.hpp"
#include "host_sim/ipopt/ipopt_solver.hpp"
#include "host_sim/ipopt/landing_tnlp.hpp"
#include "host_sim/ipopt/nlp_error.hpp"
#include "host_sim/instances/landing_f64.hpp"
#include "host_sim/verify/active_set.hpp"
#include "host_sim/verify/verify.hpp"

namespace {

using rocket::ipopt::InputTrajectory;
using rocket::ipopt::State;  // the OCP's state: the vehicle's and the command in flight (mpc/ocp_model.hpp)
using rocket::ipopt::StateTrajectory;
using Sqp = rocket::mpc::SqpSolver<double, rocket::ipopt::Dims>;
using VehicleState = rocket::model::State<double>;

// The OCP state of vehicle state [x, y, alpha, vx, vy, alpha_rate] with `in_flight` commanded.
State ocp_state(const VehicleState& s, const rocket::ipopt::Input& in_flight) {
  return rocket::mpc::OcpModel<double, rocket::ipopt::Dims>::augment(s, in_flight);
}

rocket::mpc::OcpConfig<double> reference_config() {
  return rocket::sim::ocp_config_from_scenario<double>(rocket::sim::reference_scenario(), true);
}

// The SQP's cold-start guess at x0.
void cold_guess(const rocket::mpc::OcpConfig<double>& c, const State& x0, StateTrajectory& x, InputTrajectory& u) {
  auto sqp = std::make_unique<Sqp>();
  sqp->configure(c, rocket::mpc::SqpSettings<double>{});
  sqp->cold_start(x0);
  x = sqp->states();
  u = sqp->inputs();
}

// The reference start [100, 600, 1.04, 0, 0, 0] as an OCP state (nothing in flight).
State reference_start() {
  VehicleState s0;
  s0 << 100.0, 600.0, 1.04, 0.0, 0.0, 0.0;
  return ocp_state(s0, rocket::ipopt::Input::Zero());
}

// The reference configuration for Ipopt's derivative checker, input-rate weights capped at 0.1. Its forward
// differences (relative perturbation 1e-6, host_sim/ipopt/derivative_check.hpp) are off by 0.5 H_ii 1e-6 on a
// gradient entry, and an input-rate weight w puts H = 2 w / h^2 on the input and its previous-input state:
// with w = 100 (h = 0.1 s) an error of 1e-2 against the checker's tolerance 1e-4, with w <= 0.1 at most 1e-5.
rocket::mpc::OcpConfig<double> derivative_test_config() {
  auto c = reference_config();
  for (int i = 0; i < c.input_rate_weight.size(); ++i) c.input_rate_weight[i] = std::fmin(c.input_rate_weight[i], 0.1);
  return c;
}

std::string log_path(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / ("ipopt_" + name + ".log")).string();
}

// Ipopt's checker on a short horizon of the same OCP template (same RK4, substeps, constraint rows and
// generated derivatives; the checker's cost grows like n^2 m, which rules out N = 100 in the suite), at a
// point of moderate objective (forward differences of J are accurate to ~1e-16 |J| / perturbation): the
// states of x0 moved by smooth offsets (nonzero defects), inputs around hover and off the zero nozzle, and
// every third node 1e-3 past the sink-rate limit (slacks > 0).
constexpr int kShortHorizon = 8;
using ShortDims = rocket::mpc::OcpDims<kShortHorizon, rocket::ipopt::Dims::substeps, rocket::ipopt::Dims::nbx,
                                       rocket::ipopt::Dims::ng, rocket::ipopt::Dims::nr>;
using ShortTnlp = rocket::ipopt::OcpTnlp<ShortDims>;

void expect_derivatives_pass(const State& x0, const std::string& name) {
  const auto c = derivative_test_config();
  Ipopt::SmartPtr<ShortTnlp> tnlp = new ShortTnlp(c);
  ShortTnlp::StateTrajectory x;
  ShortTnlp::InputTrajectory u;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = static_cast<double>(k);
    x[k] = x0;
    for (int i = 0; i < State::RowsAtCompileTime; ++i) x[k][i] += 0.05 * std::sin(0.3 * t + i);
    if (k % 3 == 2) x[k][4] = -(c.sink_rate_gain * x[k][1] + c.sink_rate_min) - 1e-3;
  }
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double t = static_cast<double>(k);
    u[k] << c.hover_thrust() + 20.0 * std::sin(0.7 * t), 0.1 * std::cos(0.9 * t);
  }
  ASSERT_GT(tnlp->sides().size(), 0u);
  tnlp->set_problem(x0, x, u);
  const rocket::ipopt::DerivativeTestResult r = rocket::ipopt::run_derivative_checker(
      Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)), log_path(name), rocket::ipopt::IpoptOptions{});
  ASSERT_TRUE(r.ran);
  EXPECT_NE(r.log.find("Starting derivative checker for second derivatives"), std::string::npos) << r.log;
  EXPECT_EQ(r.errors, 0) << r.log.substr(0, 20000);
}

TEST(IpoptReference, DerivativeTestSecondOrderFinalApproach) {
  VehicleState s0;
  s0 << 403.0, 12.0, 0.03, 0.4, -3.0, 0.01;
  expect_derivatives_pass(ocp_state(s0, rocket::ipopt::Input(290.0, -0.05)), "deriv_final");
}

TEST(IpoptReference, DerivativeTestSecondOrderMidDescent) {
  VehicleState s0;
  s0 << 430.0, 60.0, -0.2, -3.0, -12.0, 0.05;
  expect_derivatives_pass(ocp_state(s0, rocket::ipopt::Input(320.0, 0.1)), "deriv_mid");
}

// The checker can fail: the same point passes, and a Hessian with one wrong entry (1 added to the cost's
// thrust-thrust curvature of u_0) is reported, as exactly that one entry.
class WrongHessianTnlp final : public Ipopt::TNLP {
 public:
  explicit WrongHessianTnlp(const Ipopt::SmartPtr<ShortTnlp>& inner) : inner_(inner) {}
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nj, Ipopt::Index& nh, IndexStyleEnum& s) override {
    return inner_->get_nlp_info(n, m, nj, nh, s);
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    return inner_->get_bounds_info(n, xl, xu, m, gl, gu);
  }
  bool get_starting_point(Ipopt::Index n, bool ix, Ipopt::Number* x, bool iz, Ipopt::Number* zl, Ipopt::Number* zu,
                          Ipopt::Index m, bool il, Ipopt::Number* l) override {
    return inner_->get_starting_point(n, ix, x, iz, zl, zu, m, il, l);
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool nx, Ipopt::Number& f) override { return inner_->eval_f(n, x, nx, f); }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool nx, Ipopt::Number* g) override {
    return inner_->eval_grad_f(n, x, nx, g);
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool nx, Ipopt::Index m, Ipopt::Number* g) override {
    return inner_->eval_g(n, x, nx, m, g);
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool nx, Ipopt::Index m, Ipopt::Index ne, Ipopt::Index* r,
                  Ipopt::Index* c, Ipopt::Number* v) override {
    return inner_->eval_jac_g(n, x, nx, m, ne, r, c, v);
  }
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool nx, Ipopt::Number of, Ipopt::Index m, const Ipopt::Number* l,
              bool nl, Ipopt::Index ne, Ipopt::Index* r, Ipopt::Index* c, Ipopt::Number* v) override {
    const bool ok = inner_->eval_h(n, x, nx, of, m, l, nl, ne, r, c, v);
    if (ok && v != nullptr) v[0] += of * 1.0;  // u_0 thrust-thrust entry: 2 R_F + 1 instead of 2 R_F
    return ok;
  }
  void finalize_solution(Ipopt::SolverReturn st, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* zl,
                         const Ipopt::Number* zu, Ipopt::Index m, const Ipopt::Number* g, const Ipopt::Number* l,
                         Ipopt::Number f, const Ipopt::IpoptData* d, Ipopt::IpoptCalculatedQuantities* q) override {
    inner_->finalize_solution(st, n, x, zl, zu, m, g, l, f, d, q);
  }

 private:
  Ipopt::SmartPtr<ShortTnlp> inner_;
};

TEST(IpoptReference, DerivativeCheckerReportsAWrongHessianEntry) {
  const auto c = derivative_test_config();
  Ipopt::SmartPtr<ShortTnlp> inner = new ShortTnlp(c);
  VehicleState s0;
  s0 << 430.0, 60.0, -0.2, -3.0, -12.0, 0.05;
  const State x0 = ocp_state(s0, rocket::ipopt::Input(c.hover_thrust(), 0.05));
  ShortTnlp::StateTrajectory x;
  ShortTnlp::InputTrajectory u;
  x.fill(x0);
  u.fill(rocket::ipopt::Input(c.hover_thrust(), 0.05));
  inner->set_problem(x0, x, u);
  const rocket::ipopt::DerivativeTestResult clean = rocket::ipopt::run_derivative_checker(
      Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(inner)), log_path("deriv_clean"), rocket::ipopt::IpoptOptions{});
  ASSERT_TRUE(clean.ran);
  EXPECT_EQ(clean.errors, 0) << clean.log.substr(0, 20000);
  const rocket::ipopt::DerivativeTestResult wrong = rocket::ipopt::run_derivative_checker(
      new WrongHessianTnlp(inner), log_path("deriv_wrong"), rocket::ipopt::IpoptOptions{});
  ASSERT_TRUE(wrong.ran);
  EXPECT_EQ(wrong.errors, 1) << wrong.log.substr(0, 20000);
  EXPECT_NE(wrong.log.find("obj_hess[    0,    0]"), std::string::npos) << wrong.log.substr(0, 20000);
}

TEST(IpoptReference, ProblemSize) {
  const auto c = reference_config();
  rocket::ipopt::IpoptLandingSolver solver(c);
  constexpr int N = rocket::ipopt::kHorizon;
  constexpr int NX = rocket::ipopt::Dims::nx, NU = rocket::ipopt::Dims::nu;
  // Soft sides per stage 1..N: y lower, alpha lower + upper, the descent-rate row's two pieces (the sink rate and
  // the braking chord, each a lower side; the mission has no upper chord), two cone uppers = 7, and the two
  // lateral-speed uppers at the stages from lateral_speed_onset on (the mission: 0.5 s, stage 5 of h 0.1 s).
  ASSERT_TRUE(c.glide_slope_enabled() && c.sink_rate_enabled && c.ground_floor_enabled && c.alpha_bound_enabled);
  ASSERT_TRUE(c.lateral_speed_enabled() && c.braking_enabled() && !c.braking_upper_enabled());
  ASSERT_EQ(c.interval, 0.1);
  ASSERT_EQ(c.lateral_speed_onset, 0.5);
  const int sides = 7 * N + 2 * (N - 4);
  EXPECT_EQ(solver.constraint_count(), N * NX + sides);
  EXPECT_EQ(solver.variable_count(), N * (NX + NU) + sides);
}

// Each braking chord (a piece of the descent-rate row, mpc::set_descent_row) is one soft side per stage: without
// the chord one less, with the upper chord too one more.
TEST(IpoptReference, ProblemSizeFollowsTheBrakingChords) {
  for (const int chords : {0, 2}) {
    rocket::sim::Scenario s = rocket::sim::reference_scenario();
    if (chords == 0) s.formulation.landing.braking_gain = 0.0;
    if (chords == 2) {
      s.formulation.landing.braking_upper_gain = 0.07;
      s.formulation.landing.braking_upper_min = 39.8;
    }
    const auto c = rocket::sim::ocp_config_from_scenario<double>(s, true);
    ASSERT_EQ(c.braking_enabled(), chords == 2);
    ASSERT_EQ(c.braking_upper_enabled(), chords == 2);
    rocket::ipopt::IpoptLandingSolver solver(c);
    constexpr int N = rocket::ipopt::kHorizon;
    constexpr int NX = rocket::ipopt::Dims::nx, NU = rocket::ipopt::Dims::nu;
    const int sides = (6 + chords) * N + 2 * (N - 4);
    EXPECT_EQ(solver.constraint_count(), N * NX + sides) << chords << " chords";
    EXPECT_EQ(solver.variable_count(), N * (NX + NU) + sides) << chords << " chords";
  }
}

TEST(IpoptReference, ObjectiveIsTheNlpObjective) {
  const auto c = reference_config();
  rocket::ipopt::IpoptLandingSolver solver(c);
  const State x0 = reference_start();
  StateTrajectory x;
  InputTrajectory u;
  cold_guess(c, x0, x, u);
  const rocket::ipopt::IpoptResult r = solver.solve(x0, x, u);
  ASSERT_TRUE(r.solved) << r.status;
  auto data = std::make_unique<rocket::qp::OcpQpData<double, rocket::ipopt::Dims::Qp>>();
  rocket::mpc::set_constant_terms<double, rocket::ipopt::Dims>(c, *data);
  const double J = rocket::mpc::nlp_objective<double, rocket::ipopt::Dims>(c, *data, r.x, r.u);
  EXPECT_NEAR(r.objective, J, 1e-9 * std::fmax(1.0, std::fabs(J)));
  EXPECT_EQ(r.x[0], x0);
  EXPECT_LE(r.constr_viol, 1e-9);
}

// Ipopt's optimality test evaluated from the TNLP's callbacks (host_sim/ipopt/nlp_error.hpp): at Ipopt's own
// solution it finds Ipopt's figures and passes, also after the multipliers went through the QP's convention
// and back (the path of the SQP's solution in `rocketsim verify`); a perturbed point fails.
TEST(IpoptReference, NlpErrorIsIpoptsTest) {
  const auto c = reference_config();
  const rocket::ipopt::IpoptOptions options;
  Ipopt::SmartPtr<rocket::ipopt::LandingTnlp> tnlp = new rocket::ipopt::LandingTnlp(c);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  rocket::ipopt::configure_ipopt(*app, options);
  const State x0 = reference_start();
  StateTrajectory x;
  InputTrajectory u;
  cold_guess(c, x0, x, u);
  tnlp->set_problem(x0, x, u);
  ASSERT_EQ(app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp))), Ipopt::Solve_Succeeded);
  double dual = 0.0, viol = 0.0, compl_inf = 0.0, overall = 0.0;
  app->Statistics()->Infeasibilities(dual, viol, compl_inf, overall);

  rocket::ipopt::TnlpPoint raw;
  tnlp->solution_point(raw);
  const rocket::ipopt::NlpError e = rocket::ipopt::nlp_error(*tnlp, raw, options);
  EXPECT_TRUE(e.passed) << e.error;
  EXPECT_LE(e.error, options.tol);
  // The x-part is Ipopt's (the s-part is 0 here), up to the order of the sums: a slack's gradient sums terms of
  // soft_l1 = 1e6, whose ulp is 1.2e-10.
  EXPECT_LE(e.dual_inf, dual * (1.0 + 1e-6) + 4.0 * std::numeric_limits<double>::epsilon() * c.soft_l1);
  // Ipopt moves the bound of a slack that comes within machine precision of it by slack_move * max(1, |bound|)
  // (slack_move = eps^0.75 = 1.8e-12) and measures that row's violation against the moved bound; nlp_error
  // measures against the bound itself (with the alpha bound 1.1 active: 2.0e-12 against Ipopt's 2.3e-13). So
  // the two agree to round-off plus that move at the largest row bound. (With slack_move = 0 Ipopt's
  // restoration phase fails on this problem.)
  Ipopt::Index n_vars = 0, n_rows = 0, nnz_jac = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style{};
  ASSERT_TRUE(tnlp->get_nlp_info(n_vars, n_rows, nnz_jac, nnz_h, style));
  std::vector<double> xl(static_cast<std::size_t>(n_vars)), xu(xl.size()), gl(static_cast<std::size_t>(n_rows)),
      gu(gl.size());
  ASSERT_TRUE(tnlp->get_bounds_info(n_vars, xl.data(), xu.data(), n_rows, gl.data(), gu.data()));
  double largest_bound = 1.0;
  for (std::size_t i = 0; i < gl.size(); ++i) {
    if (gl[i] == gu[i]) continue;  // equality rows: no slack
    if (std::isfinite(gl[i]) && std::fabs(gl[i]) < 1e19) largest_bound = std::fmax(largest_bound, std::fabs(gl[i]));
    if (std::isfinite(gu[i]) && std::fabs(gu[i]) < 1e19) largest_bound = std::fmax(largest_bound, std::fabs(gu[i]));
  }
  const double slack_move = std::pow(std::numeric_limits<double>::epsilon(), 0.75);
  EXPECT_NEAR(e.constr_viol, viol, 1e-12 + slack_move * largest_bound);
  EXPECT_LE(e.constr_viol, options.constr_viol_tol);
  EXPECT_LE(e.complementarity, options.compl_inf_tol);

  rocket::qp::OcpQpSolution<double, rocket::ipopt::Dims::Qp> m;
  tnlp->solution_multipliers(m);
  rocket::ipopt::TnlpPoint mapped;
  tnlp->point_from(tnlp->solution_states(), tnlp->solution_inputs(), m, mapped);
  const rocket::ipopt::NlpError em = rocket::ipopt::nlp_error(*tnlp, mapped, options);
  EXPECT_TRUE(em.passed) << em.error << ": dual " << em.dual_inf << ", viol " << em.constr_viol << ", compl "
                         << em.complementarity;

  rocket::ipopt::TnlpPoint moved = raw;  // 1 N more thrust on u_0: the first dynamics defect
  moved.x[static_cast<std::size_t>(rocket::ipopt::LandingTnlp::u_index(0))] += 1.0;
  const rocket::ipopt::NlpError ep = rocket::ipopt::nlp_error(*tnlp, moved, options);
  EXPECT_FALSE(ep.passed);
  EXPECT_GT(ep.error, 1e4 * options.tol);
  rocket::ipopt::TnlpPoint scaled = raw;  // the dynamics multipliers 1 % off
  for (int i = 0; i < rocket::ipopt::kHorizon * rocket::ipopt::Dims::nx; ++i) {
    scaled.lambda[static_cast<std::size_t>(i)] *= 1.01;
  }
  const rocket::ipopt::NlpError es = rocket::ipopt::nlp_error(*tnlp, scaled, options);
  EXPECT_FALSE(es.passed);
  EXPECT_GT(es.error, 1e4 * options.tol);
}

// compare_active_sets: a side active at one point and far from its bound at the other is a change; one held
// less tightly at the other point (within the near tolerance) is not.
TEST(IpoptReference, ActiveSetComparison) {
  const auto c = reference_config();
  auto data = std::make_unique<rocket::verify::QpData>();
  rocket::mpc::set_constant_terms<double, rocket::ipopt::Dims>(c, *data);
  VehicleState s0;
  s0 << 100.0, 600.0, 1.04, 0.0, 0.0, 0.0;
  StateTrajectory x;
  InputTrajectory u;
  cold_guess(c, ocp_state(s0, rocket::ipopt::Input::Zero()), x, u);
  const double thrust_max = data->ubu[5][0];
  ASSERT_LT(thrust_max, 1e19);
  u[5][0] = 0.5 * (data->lbu[5][0] + thrust_max);  // thrust of u_5 far from both bounds
  const auto base = rocket::verify::compare_active_sets(*data, x, u, x, u, 1e-6, 1e-3);
  EXPECT_TRUE(base.same());
  EXPECT_EQ(base.active_a, base.active_b);

  InputTrajectory at_bound = u;
  at_bound[5][0] = thrust_max;
  const auto changed = rocket::verify::compare_active_sets(*data, x, at_bound, x, u, 1e-6, 1e-3);
  EXPECT_FALSE(changed.same());
  EXPECT_EQ(changed.active_a, base.active_a + 1);
  EXPECT_EQ(changed.only_a, 1);
  EXPECT_EQ(changed.only_b, 0);

  InputTrajectory near = u;
  near[5][0] = thrust_max - 1e-4 * thrust_max;  // not active, but near the bound
  const auto loose = rocket::verify::compare_active_sets(*data, x, at_bound, x, near, 1e-6, 1e-3);
  EXPECT_TRUE(loose.same());
  EXPECT_EQ(loose.active_b, base.active_b);
}

// The SQP's solution in Ipopt's test: it stops at its own, looser KKT tolerance (1e-8 against Ipopt's 1e-10),
// so it need not pass, but with its multipliers mapped to Ipopt's convention it is within the SQP's precision
// (a wrong sign or a missing multiplier shows as a dual infeasibility of the multiplier's size).
void expect_near_ipopt_test(const rocket::verify::SampleResult& r, const std::string& label) {
  EXPECT_LE(r.sqp_by_ipopt.error, 1e-6) << label;
  EXPECT_LE(r.sqp_by_ipopt.dual_inf, 1e-3) << label;
  EXPECT_LE(r.sqp_by_ipopt.constr_viol, 1e-6) << label;
  EXPECT_LE(r.sqp_qp_multipliers_kkt, 1e-8) << label;  // the multipliers handed over pass the SQP's own test
}

// The SQP and Ipopt both solved from the RTI plan at the state and reached the same minimum: equal cost, no worse,
// the same active set, and Ipopt's solution passes the SQP's test (docs/verification.md).
rocket::verify::SampleResult expect_same_minimum(const VehicleState& start, double lead, const std::string& label,
                                                 const rocket::verify::VerifyOptions& o = {}) {
  const rocket::verify::SampleResult r =
      rocket::verify::verify_from(rocket::sim::reference_scenario(), start, lead, o, "state", label);
  EXPECT_EQ(r.sqp_status, "solved") << label;
  EXPECT_EQ(r.ipopt_status, "solved") << label;
  EXPECT_LE(r.cost_rel, 1e-8) << label;
  EXPECT_TRUE(r.no_worse) << label;
  EXPECT_TRUE(r.active.same()) << label << " only_sqp " << r.active.only_a << " only_ipopt " << r.active.only_b;
  EXPECT_TRUE(r.same_minimum) << label;
  EXPECT_TRUE(r.ipopt_by_sqp_passed) << label << " " << r.cross_start_kkt;
  expect_near_ipopt_test(r, label);
  return r;
}

// Fast subset of `rocketsim verify`: the same minimum, and the inputs within the agreement tolerance.
void expect_agree(const VehicleState& start, double lead, const std::string& label) {
  const rocket::verify::SampleResult r = expect_same_minimum(start, lead, label);
  EXPECT_LE(r.du_rel, 1e-6) << label;
  EXPECT_TRUE(r.agree) << label << " du_rel " << r.du_rel << " cost_rel " << r.cost_rel;
}

TEST(IpoptReference, AgreesWithSqpAlongReferenceLanding) {
  VehicleState x0;
  x0 << 100.0, 600.0, 1.04, 0.0, 0.0, 0.0;
  expect_agree(x0, 12.0, "reference t=12");
}

// Late in the descent (t = 16 s). Solved to the verification's 1e-12 (about Ipopt's 1e-10) both agree and pass
// each other's test. Stopped at the flight tolerance 1e-8 (`--sqp-tol 0`) the SQP reaches the same minimum, and
// its inputs still agree: the least determined one, the last thrust u_{N-1} (it acts only on the terminal state),
// has the curvature of its rate weight, 2 w / h^2 = 0.2 per N^2 (mission input_rate_weight), besides its own
// 2 R = 2e-4, so a KKT residual eps leaves it known to about eps * scale / 0.2 (with R alone 1000 times less
// well: 1e-6..1e-5 of the range; verify runs the SQP tighter than it certifies for such inputs).
TEST(IpoptReference, AgreesWithSqpLateInTheReferenceLanding) {
  VehicleState x0;
  x0 << 100.0, 600.0, 1.04, 0.0, 0.0, 0.0;
  const rocket::verify::SampleResult tight = expect_same_minimum(x0, 16.0, "reference t=16");
  EXPECT_LE(tight.du_rel, 1e-6);
  EXPECT_TRUE(tight.agree) << "du_rel " << tight.du_rel << " cost_rel " << tight.cost_rel;
  EXPECT_TRUE(tight.cross_certified) << "Ipopt's error at the SQP's point " << tight.sqp_by_ipopt.error;
  rocket::verify::VerifyOptions flight;
  flight.sqp_kkt_tolerance = 0.0;  // the flight default, 1e-8
  const rocket::verify::SampleResult loose = expect_same_minimum(x0, 16.0, "reference t=16, flight tolerance", flight);
  EXPECT_LE(loose.du_rel, 1e-6);
}

// Inside the envelope both solvers converge, often to different local minima of the non-convex NLP from
// the same guess. That they solve the same problem is shown by the cross-check: Ipopt's solution with its
// multipliers satisfies the SQP's own KKT conditions, and the SQP started there stays there.
void expect_same_problem(const VehicleState& start, double lead, const std::string& label) {
  rocket::verify::VerifyOptions o;
  const rocket::verify::SampleResult r =
      rocket::verify::verify_from(rocket::sim::reference_scenario(), start, lead, o, "state", label);
  EXPECT_EQ(r.sqp_status, "solved") << label;
  EXPECT_EQ(r.ipopt_status, "solved") << label;
  EXPECT_LE(r.cross_start_kkt, 1e-8) << label;
  EXPECT_TRUE(r.cross_agree) << label << " cross du_rel " << r.cross_du_rel << " cost_rel " << r.cross_cost_rel;
  EXPECT_TRUE(r.verdict == "agree" || r.verdict == "local_minima") << label << ": " << r.verdict;
  EXPECT_TRUE(r.ipopt_by_sqp_passed) << label;
  expect_near_ipopt_test(r, label);
}

TEST(IpoptReference, SolvesTheSqpProblemInsideEnvelope) {
  VehicleState a;
  a << 700.0, 900.0, -0.5, 10.0, -20.0, 0.1;
  expect_same_problem(a, 1.0, "envelope a");
  VehicleState b;
  b << 50.0, 750.0, 0.8, -15.0, 5.0, -0.15;
  expect_same_problem(b, 1.0, "envelope b");
}

TEST(IpoptReference, SolvesTheSqpProblemEarlyInTheReferenceLanding) {
  VehicleState x0;
  x0 << 100.0, 600.0, 1.04, 0.0, 0.0, 0.0;
  expect_same_problem(x0, 1.0, "reference t=1");
}

}  // namespace
