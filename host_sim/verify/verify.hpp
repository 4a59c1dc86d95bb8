// `rocketsim verify`: the firmware SQP (full mode, warm-started) against the Ipopt reference on the same
// discretized landing OCP, at states along the reference landing and across the landing envelope
// (docs/verification.md).
//
// At every sample state x0 both solvers start from THE SAME primal guess: the RTI controller's plan at x0
// (the firmware FlightController flown in closed loop by sim::simulate(); at the sample tick a copy of its
// solver takes the RTI feedback step at x0, exactly as the controller does). The SQP copy then runs
// solve(x0, sqp_max_iterations) from that plan and its duals; Ipopt gets the plan's states and inputs.
// Compared: max_k,i |u_sqp - u_ipopt|_ki / range_i (range = thrust_max - thrust_min, 2 nozzle_max) and
// |J_sqp - J_ipopt| / max(1, |J_ipopt|) with J = mpc::nlp_objective; agree = both within the tolerances.
// For a non-convex NLP also: cross-certification (each solution passes the other solver's optimality
// test), no worse minimum (J_sqp <= J_ipopt) and agreement at the same minimum (docs/verification.md).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/mpc/sqp_settings.hpp"
#include "host_sim/common/types.hpp"
#include "host_sim/ipopt/ipopt_solver.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/report.hpp"
#include "host_sim/verify/active_set.hpp"

namespace rocket::verify {

using sim::Vec2;
using sim::Vec6;

struct VerifyOptions {
  double trajectory_every = 1.0;    // [s] sample period along the reference landing (first sample at this time)
  double envelope_lead = 1.0;       // [s] RTI closed loop flown from an envelope point before its sample
  bool envelope_corners = true;     // the 64 corners of the landing envelope (docs/cli.md)
  int envelope_random = 16;         // fixed-seed uniform points inside the envelope
  std::uint64_t seed = 20261213;    // seed of those points
  int max_samples = 0;              // > 0: at most this many samples, evenly spread over both sets
  int sqp_max_iterations = 200;     // SqpSolver::solve cap
  // The SQP runs to this KKT tolerance (its full-mode QPs to 1e-2 of it), as Ipopt runs to its tol (1e-10):
  // both solutions computed well below the level they are certified at. 1e-12 in the SQP's measure is about
  // Ipopt's 1e-10 in Ipopt's (its objective scaling to a largest gradient of 100 makes the SQP's relative
  // measure ~100 times looser; docs/verification.md). <= 0: the flight default (SqpSettings::kkt_tolerance,
  // 1e-8) and its QP tolerance.
  double sqp_kkt_tolerance = 1e-12;
  // The KKT tolerance the SQP runs to: sqp_kkt_tolerance, or the flight default where that is <= 0.
  double effective_sqp_kkt_tolerance() const {
    return sqp_kkt_tolerance > 0.0 ? sqp_kkt_tolerance : mpc::SqpSettings<double>{}.kkt_tolerance;
  }
  // cross_certified: each solution passes the other solver's test at this level (the flight full-mode
  // SQP's KKT tolerance, SqpSettings::kkt_tolerance).
  double certify_tolerance = 1e-8;
  double du_tolerance = 1e-6;       // agree: max_du_rel <= this
  double cost_tolerance = 1e-8;     // agree: cost_rel <= this
  double no_worse_tolerance = 1e-8; // no_worse: J_sqp <= J_ipopt + this * max(1, |J_ipopt|)
  double activity_tolerance = 1e-6; // same_minimum: a side is active when its gap <= this * max(1, |bound|)
  double near_tolerance = 1e-3;     // ... and near its bound when its gap <= this * max(1, |bound|)
  double basin_du_rel = 1e-2;       // same_minimum: du_rel <= this (the same basin)
  ipopt::IpoptOptions ipopt{};      // the reference's options
  bool closed_loop = false;         // also fly RTI and Ipopt-every-tick landings of the scenario and compare
  std::function<void(const std::string&)> progress;  // one line per sample (optional; e.g. to stderr)
};

// One compared state.
struct SampleResult {
  std::string kind;     // "trajectory", "corner" or "random"
  std::string label;    // e.g. "t=3.00" or "corner 17"
  double t = 0.0;       // [s] time of the sample in its closed-loop run
  Vec6 x0 = Vec6::Zero();  // the sample state
  std::string rti_status;  // status of the RTI feedback that produced the shared guess
  // SQP (firmware, full mode)
  std::string sqp_status;
  bool sqp_converged = false;
  int sqp_iterations = 0;
  int sqp_qp_iterations = 0;
  double sqp_kkt = 0.0;   // the SQP's scaled NLP KKT residual (mpc::ocp_kkt_residual)
  double sqp_us = 0.0;    // [us] wall time of SqpSolver::solve
  double sqp_cost = 0.0;  // J (mpc::nlp_objective)
  double sqp_defect = 0.0;  // [state units] max |F(x_k, u_k) - x_{k+1}| of the returned plan
  // Ipopt
  std::string ipopt_status;
  bool ipopt_converged = false;
  int ipopt_iterations = 0;
  double ipopt_kkt = 0.0;        // Ipopt's unscaled overall NLP error
  double ipopt_dual_inf = 0.0;   // unscaled
  double ipopt_constr_viol = 0.0;
  double ipopt_compl = 0.0;
  double ipopt_us = 0.0;    // [us] wall time of the Ipopt solve
  double ipopt_cost = 0.0;  // J (mpc::nlp_objective at Ipopt's solution)
  double ipopt_defect = 0.0;  // [state units] max |F(x_k, u_k) - x_{k+1}| of Ipopt's solution
  // comparison
  double du_rel = 0.0;      // max |du| / input range over the horizon
  double dx_max = 0.0;      // [state units] max |dx| over the horizon (information)
  double cost_rel = 0.0;    // |J_sqp - J_ipopt| / max(1, |J_ipopt|)
  bool agree = false;
  // Cross-check: the SQP (full mode) started at Ipopt's solution and multipliers. If it stays
  // there (cross_agree), Ipopt's point is also a solution of the SQP's problem: a sample that does not
  // agree then shows two local minima of the same NLP, not a formulation mismatch.
  double cross_start_kkt = 0.0;  // the SQP's KKT residual at Ipopt's solution and multipliers
  std::string cross_status;
  int cross_iterations = 0;
  double cross_du_rel = 0.0;    // max |du| / input range, SQP-from-Ipopt against Ipopt
  double cross_cost_rel = 0.0;  // |J_cross - J_ipopt| / max(1, |J_ipopt|)
  bool cross_agree = false;
  // Cross-certification: each converged solution passes the other solver's optimality measure at
  // VerifyOptions::certify_tolerance (1e-8).
  ipopt::NlpError sqp_by_ipopt;      // Ipopt's test at the SQP's solution with its QP multipliers (qp_solution())
  double sqp_qp_multipliers_kkt = 0.0;  // the SQP's own KKT residual there, with those multipliers
  bool sqp_by_ipopt_passed = false;  // the SQP converged and sqp_by_ipopt.error <= that tolerance
  bool ipopt_by_sqp_passed = false;  // Ipopt converged and cross_start_kkt <= that tolerance
  bool cross_certified = false;      // both
  // No worse minimum: the SQP converged and J_sqp <= J_ipopt + no_worse_tolerance max(1, |J_ipopt|), or the
  // SQP converged and Ipopt did not.
  bool no_worse = false;
  // Same minimum: both converged, the same active set (a = SQP, b = Ipopt; compare_active_sets with
  // activity_tolerance, near_tolerance) and du_rel <= basin_du_rel.
  ActiveSetComparison active;
  bool same_minimum = false;
  // "agree", "local_minima" (not agree, cross_agree: two minima of the same problem; see lower_cost),
  // "sqp_not_converged", "ipopt_not_converged" or "disagree".
  std::string verdict;
  std::string lower_cost;  // "sqp", "ipopt" or "equal" (within the cost tolerance)
};

// RTI landing vs Ipopt-every-tick landing of one scenario.
struct ClosedLoopComparison {
  sim::SimulationReport rti;
  sim::SimulationReport ipopt;
  double max_position_deviation = 0.0;  // [m] max over common ticks of |(x, y)_rti - (x, y)_ipopt|
  double max_deviation_t = 0.0;         // [s] where
  sim::SampleStats rti_solve_us;        // [us] controller-reported: RTI feedback time per tick
  sim::SampleStats ipopt_solve_us;      // [us] wall time of the Ipopt solve per tick
  sim::SampleStats ipopt_iterations;
  double median_ratio = 0.0;            // ipopt median / rti median
  double max_ratio = 0.0;               // ipopt max / rti max
};

struct VerifyReport {
  std::string scenario;
  VerifyOptions options;
  std::vector<SampleResult> samples;
  int agree = 0;
  int local_minima = 0;        // samples with verdict "local_minima"
  int ipopt_lower = 0;         // ... of which Ipopt's minimum has the lower cost
  int disagree = 0;            // verdict "disagree"
  int sqp_converged = 0;
  int ipopt_converged = 0;
  int cross_certified = 0;     // samples with cross_certified
  int no_worse = 0;            // samples with no_worse
  int same_minimum = 0;        // samples with same_minimum
  int same_minimum_agree = 0;  // ... of which agree
  double max_du_rel = 0.0;
  double max_cost_rel = 0.0;
  double sqp_us_median = 0.0;
  double ipopt_us_median = 0.0;
  std::optional<ClosedLoopComparison> closed_loop;
};

// The envelope sample points: the 64 corners (if enabled) then the random points.
std::vector<std::pair<std::string, Vec6>> envelope_points(const VerifyOptions& options);

// Compares the solvers at the state reached after `lead` seconds [s] of RTI closed loop from `start`
// (lead = 0: at `start`, the guess then being the controller's first-tick cold start + SQP).
SampleResult verify_from(const sim::Scenario& scenario, const Vec6& start, double lead, const VerifyOptions& options,
                         const std::string& kind = "state", const std::string& label = "");

// The whole run.
VerifyReport run_verify(const sim::Scenario& scenario, const VerifyOptions& options);

// Closed-loop RTI vs Ipopt-every-tick landing of the scenario.
ClosedLoopComparison compare_closed_loop(const sim::Scenario& scenario, const ipopt::IpoptOptions& options);

nlohmann::ordered_json to_json(const SampleResult& s);
nlohmann::ordered_json to_json(const VerifyReport& report);  // docs/cli.md verify fields + samples_detail
std::string to_table(const VerifyReport& report);            // human-readable summary and per-sample table

}  // namespace rocket::verify
