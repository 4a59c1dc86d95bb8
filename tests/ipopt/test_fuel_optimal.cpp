// The fuel-optimal reference of `rocketsim optimal` (host_sim/ipopt/fuel_optimal_*): the interval derivatives
// of the RK4 step, Ipopt's derivative checker on the free-final-time NLP, and the reference scenario's three
// solutions against the dynamics, their bounds and terminal conditions, the momentum bound, each other and the
// simulator's own plant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "host_sim/ipopt/derivative_check.hpp"
#include "host_sim/ipopt/fuel_optimal_guess.hpp"
#include "host_sim/ipopt/fuel_optimal_report.hpp"
#include "host_sim/ipopt/fuel_optimal_tnlp.hpp"
#include "host_sim/ipopt/rk4_interval_derivatives.hpp"
#include "host_sim/plant/rk4_plant.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace {

using rocket::ipopt::FuelOptimalProblem;
using rocket::ipopt::FuelOptimalReport;
using rocket::ipopt::FuelOptimalResult;
using rocket::ipopt::FuelOptimalTrajectory;
using State = rocket::model::State<double>;
using Input = rocket::model::Input<double>;
namespace gen = rocket::gen;
constexpr int M = rocket::ipopt::kFuelOptimalSubsteps;

// A state mid-descent, tilted and turning, and an input off-centre.
State sample_state() {
  State s;
  s << 150.0, 300.0, 0.6, 12.0, -40.0, -0.3;
  return s;
}
Input sample_input() { return Input(430.0, 0.25); }

rocket::model::ModelParams<double> reference_params() {
  return rocket::model::model_parameters(rocket::model::reference_vehicle<double>());
}

// The reference scenario solved once for the tests below (N = 100, the command's default).
const FuelOptimalReport& reference_report() {
  static const FuelOptimalReport report = rocket::ipopt::run_fuel_optimal(rocket::sim::reference_scenario(), "", 100);
  return report;
}

TEST(FuelOptimalDerivatives, IntervalDerivativeMatchesCentralDifferences) {
  const auto p = reference_params();
  const State s = sample_state();
  const Input u = sample_input();
  const double h = 0.2;
  State next;
  State dh;
  rocket::ipopt::rk4_step_interval_derivative<M>(s, u, p, h, next, dh);
  // The value is the firmware's step (the same arithmetic on the Jet's value part).
  const State firmware = rocket::model::rk4_step<M>(s, u, p, h);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(next[i], firmware[i]) << i;
  // Central differences: truncation ~ d^2 F'''/6 ~ 1e-10 and rounding ~ 1e-16 |F| / d ~ 1e-9 for d = 1e-5.
  const double d = 1e-5;
  const State fd = (rocket::model::rk4_step<M>(s, u, p, h + d) - rocket::model::rk4_step<M>(s, u, p, h - d)) / (2 * d);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(dh[i], fd[i], 1e-6 * (1.0 + std::fabs(fd[i]))) << i;
}

TEST(FuelOptimalDerivatives, IntervalTermsMatchTheFirmwareSensitivitiesAndDifferences) {
  const auto p = reference_params();
  const State s = sample_state();
  const Input u = sample_input();
  const double h = 0.2;
  State mu;
  mu << 0.7, -1.3, 2.0, 0.4, -0.9, 1.5;
  const rocket::ipopt::StepIntervalTerms t = rocket::ipopt::rk4_step_interval_terms<M>(s, u, p, h, mu);
  State next;
  rocket::model::StateInputJacobian<double> AB;
  rocket::model::rk4_step_with_sensitivities<M>(s, u, p, h, next, AB);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 8; ++j) EXPECT_NEAR(t.jacobian(i, j), AB(i, j), 1e-12 * (1.0 + std::fabs(AB(i, j)))) << i << "," << j;
  }
  // The h row: d/dh of the gradient of mu' F over [s; u; h], by central differences of the exact gradients.
  const auto gradient = [&](double hh) {
    State n1;
    rocket::model::StateInputJacobian<double> J;
    rocket::model::rk4_step_with_sensitivities<M>(s, u, p, hh, n1, J);
    State n2;
    State dF;
    rocket::ipopt::rk4_step_interval_derivative<M>(s, u, p, hh, n2, dF);
    rocket::ipopt::StepArgVector g;
    g.head<8>() = J.transpose() * mu;
    g[8] = mu.dot(dF);
    return g;
  };
  const double d = 1e-5;
  const rocket::ipopt::StepArgVector fd = (gradient(h + d) - gradient(h - d)) / (2 * d);
  for (int j = 0; j < 9; ++j) EXPECT_NEAR(t.hessian_row[j], fd[j], 1e-6 * (1.0 + std::fabs(fd[j]))) << j;
}

// Ipopt's checker (first and second derivatives, every entry) on a short horizon of the same TNLP: T and its
// couplings included. h = T / N = 0.2 s keeps the checker's forward differences accurate (at h of seconds
// their own error reaches its tolerance).
void expect_checker_clean(const FuelOptimalProblem& problem, const std::string& log_name) {
  FuelOptimalTrajectory g = rocket::ipopt::free_fall_brake_guess(problem);
  g.T = 0.2 * problem.nodes;
  for (std::size_t k = 0; k < g.u.size(); ++k) {  // thrust and nozzle off their bounds, turning, tilted
    const double kk = static_cast<double>(k);
    g.u[k] << 200.0 + 30.0 * kk, 0.1 - 0.03 * kk;
    g.x[k + 1][gen::kAlphaRate] = 0.05 * (kk + 1.0);
    g.x[k + 1][gen::kAlpha] += 0.02;
    g.x[k + 1][gen::kY] = std::max(g.x[k + 1][gen::kY], 0.3);
  }
  Ipopt::SmartPtr<rocket::ipopt::FuelOptimalTnlp> tnlp = new rocket::ipopt::FuelOptimalTnlp(problem);
  tnlp->set_guess(g);
  const std::string log = (std::filesystem::path(testing::TempDir()) / log_name).string();
  const rocket::ipopt::DerivativeTestResult r = rocket::ipopt::run_derivative_checker(
      Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)), log, rocket::ipopt::fuel_optimal_ipopt_options());
  ASSERT_TRUE(r.ran);
  EXPECT_EQ(r.errors, 0) << r.log.substr(0, 4000);
}

TEST(FuelOptimalDerivatives, IpoptCheckerFindsNoErrorWithEveryRow) {
  FuelOptimalProblem p = rocket::ipopt::margin_problem(rocket::sim::reference_scenario(), 6);
  ASSERT_TRUE(p.sink_rate_row);
  expect_checker_clean(p, "fuel_optimal_margin_checker.log");
}

TEST(FuelOptimalDerivatives, IpoptCheckerFindsNoErrorWithTheFlightRows) {
  FuelOptimalProblem p = rocket::ipopt::flight_rows_problem(rocket::sim::reference_scenario(), 6);
  ASSERT_TRUE(p.glide_slope_rows);
  ASSERT_TRUE(p.lateral_speed_rows);
  expect_checker_clean(p, "fuel_optimal_flight_rows_checker.log");
}

TEST(FuelOptimalDerivatives, IpoptCheckerFindsNoErrorOnTheBareProblem) {
  expect_checker_clean(rocket::ipopt::bare_problem(rocket::sim::reference_scenario(), 6),
                       "fuel_optimal_bare_checker.log");
}

// The glide-slope cone and the lateral-speed limit at s, each where `p` has it, to within tol.
bool within_flight_rows(const FuelOptimalProblem& p, const State& s, double tol) {
  const bool cone = !p.glide_slope_rows ||
                    std::fabs(s[gen::kX] - p.pad_x) <= p.glide_slope * s[gen::kY] + p.glide_offset + tol;
  const bool lateral = !p.lateral_speed_rows ||
                       std::fabs(s[gen::kVx]) <= p.lateral_speed_gain * s[gen::kY] + p.lateral_speed_min + tol;
  return cone && lateral;
}

// Every constraint of `p` at the result, to the solver's tolerances (constr_viol_tol 1e-9) with margin.
void expect_feasible(const FuelOptimalProblem& p, const FuelOptimalResult& r) {
  ASSERT_TRUE(r.solved) << p.name << ": " << r.status;
  const FuelOptimalTrajectory& t = r.trajectory;
  ASSERT_EQ(t.u.size(), static_cast<std::size_t>(p.nodes));
  ASSERT_EQ(t.x.size(), static_cast<std::size_t>(p.nodes) + 1);
  EXPECT_EQ(t.x[0], p.x0);
  const double tol = 1e-7;
  const auto params = rocket::model::model_parameters(p.vehicle);
  const double h = t.interval();
  for (std::size_t k = 0; k < t.u.size(); ++k) {
    const State next = rocket::model::rk4_step<M>(t.x[k], t.u[k], params, h);
    EXPECT_LE((next - t.x[k + 1]).cwiseAbs().maxCoeff(), tol) << p.name << " defect " << k;
    EXPECT_GE(t.u[k][gen::kThrust], p.thrust_min - tol) << k;
    EXPECT_LE(t.u[k][gen::kThrust], p.thrust_max + tol) << k;
    EXPECT_LE(std::fabs(t.u[k][gen::kNozzle]), p.nozzle_max + tol) << k;
  }
  for (std::size_t k = 1; k < t.x.size(); ++k) {
    const State& s = t.x[k];
    EXPECT_LE(std::fabs(s[gen::kAlpha]), p.alpha_max + tol) << k;
    if (p.ground_row) {
      EXPECT_GE(s[gen::kY], -tol) << k;
    }
    if (k + 1 < t.x.size()) {
      // no contact before T: both base corners above the pad
      EXPECT_GE(rocket::model::lowest_point_height(s, p.vehicle), -tol) << p.name << " node " << k;
      if (p.sink_rate_row) {
        EXPECT_GE(s[gen::kVy], -(p.sink_rate_gain * s[gen::kY] + p.sink_rate_min) - tol) << p.name << " node " << k;
      }
      EXPECT_TRUE(within_flight_rows(p, s, tol)) << p.name << " node " << k;
    }
  }
  // Terminal: on the pad, upright, at rest but for a sink rate inside the window.
  const State& xN = t.x.back();
  EXPECT_NEAR(xN[gen::kX], p.pad_x, 1e-9);
  EXPECT_NEAR(xN[gen::kY], 0.0, 1e-9);
  EXPECT_NEAR(xN[gen::kAlpha], 0.0, 1e-9);
  EXPECT_NEAR(xN[gen::kVx], 0.0, 1e-9);
  EXPECT_NEAR(xN[gen::kAlphaRate], 0.0, 1e-9);
  EXPECT_GE(xN[gen::kVy], -p.touchdown_vy - 1e-9);
  EXPECT_LE(xN[gen::kVy], 1e-9);
  EXPECT_GE(t.T, p.t_lower);
  EXPECT_LE(t.T, p.t_upper);
  EXPECT_NEAR(r.fuel_impulse, t.fuel_impulse(), 1e-9 * r.fuel_impulse);
  EXPECT_EQ(r.touchdown_t, t.T);
}

TEST(FuelOptimal, ReferenceSolutionsSatisfyDynamicsBoundsAndTerminalConditions) {
  const FuelOptimalReport& rep = reference_report();
  expect_feasible(rep.margin_problem, rep.margin);
  expect_feasible(rep.bare_problem, rep.bare);
  expect_feasible(rep.flight_rows_problem, rep.flight_rows);
  EXPECT_DOUBLE_EQ(rep.margin_problem.thrust_max, 0.85 * rocket::sim::reference_scenario().vehicle.thrust_max);
  EXPECT_DOUBLE_EQ(rep.bare_problem.thrust_max, rocket::sim::reference_scenario().vehicle.thrust_max);
  EXPECT_TRUE(rep.margin_touchdown.within_tolerances);
  EXPECT_TRUE(rep.bare_touchdown.within_tolerances);
  EXPECT_TRUE(rep.flight_rows_touchdown.within_tolerances);
}

TEST(FuelOptimal, FuelIsAtLeastTheMomentumBound) {
  const FuelOptimalReport& rep = reference_report();
  const std::pair<const FuelOptimalProblem*, const FuelOptimalResult*> solved[] = {
      {&rep.margin_problem, &rep.margin}, {&rep.bare_problem, &rep.bare}, {&rep.flight_rows_problem, &rep.flight_rows}};
  for (const auto& [problem, pr] : solved) {
    const FuelOptimalProblem& p = *problem;
    ASSERT_TRUE(pr->solved);
    const FuelOptimalTrajectory& t = pr->trajectory;
    const double m = p.vehicle.mass;
    const double g = p.vehicle.gravity;
    // From rest: sum h F_k >= m |(vx_N - vx_0, vy_N - vy_0 + g T)| >= m (g T - touchdown_vy). Slack for the
    // defects (<= 1e-7 m/s per interval, weighted by m).
    const double slack = m * 1e-7 * p.nodes;
    EXPECT_GE(pr->fuel_impulse, rocket::ipopt::momentum_bound(p, t) - slack) << p.name;
    EXPECT_GE(pr->fuel_impulse, m * (g * t.T - p.touchdown_vy) - slack) << p.name;
    // and at most full thrust all the way
    EXPECT_LE(pr->fuel_impulse, p.thrust_max * t.T + 1e-6) << p.name;
  }
}

TEST(FuelOptimal, BareBoundIsBelowTheMarginProblemAndLandsSooner) {
  const FuelOptimalReport& rep = reference_report();
  ASSERT_TRUE(rep.margin.solved);
  ASSERT_TRUE(rep.bare.solved);
  // The bare problem is a relaxation of the margin problem (more thrust, the same or a wider attitude bound, no
  // sink-rate row, no y >= 0), so its minimum is no higher.
  EXPECT_GE(rep.bare_problem.alpha_max, rep.margin_problem.alpha_max);
  EXPECT_LE(rep.bare.fuel_impulse, rep.margin.fuel_impulse);
  // With more thrust and no sink-rate limit the bare landing brakes later and harder.
  EXPECT_LE(rep.bare.touchdown_t, rep.margin.touchdown_t);
}

TEST(FuelOptimal, FlightRowsCostAtLeastTheMarginProblem) {
  const FuelOptimalReport& rep = reference_report();
  ASSERT_TRUE(rep.margin.solved);
  ASSERT_TRUE(rep.flight_rows.solved);
  // The flight-rows problem is the margin problem with more rows: the margin problem is its relaxation, and
  // the reference start lies 300 m beside the pad, where the cone and the lateral-speed limit bind.
  EXPECT_EQ(rep.flight_rows_problem.thrust_max, rep.margin_problem.thrust_max);
  EXPECT_EQ(rep.flight_rows_problem.alpha_max, rep.margin_problem.alpha_max);
  EXPECT_GT(rep.flight_rows.fuel_impulse, rep.margin.fuel_impulse);
  // and the margin problem's solution violates them: it travels sideways near the ground
  bool outside = false;
  for (const State& s : rep.margin.trajectory.x) {
    outside = outside || !within_flight_rows(rep.flight_rows_problem, s, 0.0);
  }
  EXPECT_TRUE(outside);
}

// The plan, flown open loop on the simulator's RK4 plant (1 ms steps, contact at the lowest base corner),
// touches down inside the scenario's tolerances within one interval of T.
void expect_plant_lands(const FuelOptimalProblem& p, const FuelOptimalResult& r) {
  ASSERT_TRUE(r.solved);
  const rocket::sim::Scenario scenario = rocket::sim::reference_scenario();
  rocket::sim::Rk4Plant plant(scenario.vehicle, scenario.simulation.plant_step);
  plant.reset(0.0, p.x0);
  const FuelOptimalTrajectory& t = r.trajectory;
  const double h = t.interval();
  for (std::size_t k = 0; k < t.u.size() && !plant.touchdown(); ++k) plant.advance(t.u[k], h);
  if (!plant.touchdown()) plant.advance(t.u.back(), h);  // the plant may be a hair above the pad at T
  ASSERT_TRUE(plant.touchdown().has_value()) << p.name;
  const rocket::sim::TouchdownEvent& td = *plant.touchdown();
  const rocket::sim::TouchdownConfig& tol = scenario.touchdown;
  EXPECT_NEAR(td.t, t.T, h) << p.name;
  EXPECT_LE(std::fabs(td.state[gen::kX] - p.pad_x), tol.x_err) << p.name;
  EXPECT_LE(std::fabs(td.state[gen::kVx]), tol.vx) << p.name;
  EXPECT_LE(std::fabs(td.state[gen::kVy]), tol.vy) << p.name;
  EXPECT_LE(std::fabs(td.state[gen::kAlpha]), tol.alpha) << p.name;
  EXPECT_LE(std::fabs(td.state[gen::kAlphaRate]), tol.alpha_rate) << p.name;
}

TEST(FuelOptimal, PlansLandOnTheSimulatorPlant) {
  const FuelOptimalReport& rep = reference_report();
  expect_plant_lands(rep.margin_problem, rep.margin);
  expect_plant_lands(rep.bare_problem, rep.bare);
  expect_plant_lands(rep.flight_rows_problem, rep.flight_rows);
}

TEST(FuelOptimal, ProblemsReadTheLandingFormulation) {
  rocket::sim::Scenario s = rocket::sim::reference_scenario();
  s.formulation.landing.sink_rate_gain = 0.4;
  s.formulation.landing.sink_rate_min = 0.2;
  s.formulation.landing.alpha_max = 0.9;
  s.touchdown.vy = 0.1;  // tighter than the designed touchdown speed: the window follows it
  const FuelOptimalProblem m = rocket::ipopt::margin_problem(s, 50);
  EXPECT_EQ(m.nodes, 50);
  EXPECT_TRUE(m.sink_rate_row);
  EXPECT_EQ(m.sink_rate_gain, 0.4);
  EXPECT_EQ(m.sink_rate_min, 0.2);
  EXPECT_EQ(m.alpha_max, 0.9);
  EXPECT_EQ(m.touchdown_vy, 0.1);
  EXPECT_EQ(m.t_upper, s.touchdown.t_max);
  EXPECT_TRUE(m.ground_row);
  EXPECT_FALSE(m.glide_slope_rows);
  EXPECT_FALSE(m.lateral_speed_rows);
  s.formulation.landing.glide_slope = 0.8;
  s.formulation.landing.glide_offset = 0.4;
  s.formulation.landing.lateral_speed_gain = 0.3;
  s.formulation.landing.lateral_speed_min = 0.07;
  const FuelOptimalProblem f = rocket::ipopt::flight_rows_problem(s, 50);
  EXPECT_TRUE(f.glide_slope_rows);
  EXPECT_EQ(f.glide_slope, 0.8);
  EXPECT_EQ(f.glide_offset, 0.4);
  EXPECT_TRUE(f.lateral_speed_rows);
  EXPECT_EQ(f.lateral_speed_gain, 0.3);
  EXPECT_EQ(f.lateral_speed_min, 0.07);
  EXPECT_EQ(f.sink_rate_gain, 0.4);
  EXPECT_EQ(f.thrust_max, m.thrust_max);
  s.formulation.landing.glide_slope = 0.0;  // off
  s.formulation.landing.lateral_speed_gain = 0.0;
  EXPECT_FALSE(rocket::ipopt::flight_rows_problem(s, 50).glide_slope_rows);
  EXPECT_FALSE(rocket::ipopt::flight_rows_problem(s, 50).lateral_speed_rows);
  const FuelOptimalProblem b = rocket::ipopt::bare_problem(s, 50);
  EXPECT_FALSE(b.sink_rate_row);
  EXPECT_FALSE(b.ground_row);
  EXPECT_EQ(b.alpha_max, rocket::ipopt::kBareAlphaMax);
  EXPECT_EQ(b.touchdown_vy, 0.1);
  EXPECT_EQ(b.thrust_max, s.vehicle.thrust_max);
}

TEST(FuelOptimal, RejectsAStartOnThePad) {
  rocket::sim::Scenario s = rocket::sim::reference_scenario();
  s.initial.state << 400.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  EXPECT_FALSE(rocket::ipopt::check_problem(rocket::ipopt::margin_problem(s, 100)).empty());
  EXPECT_THROW(rocket::ipopt::run_fuel_optimal(s, "", 100), std::invalid_argument);
}

}  // namespace
