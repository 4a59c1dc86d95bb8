#include "host_sim/verify/verify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <utility>

#include "firmware/app/flight_controller.hpp"
#include "firmware/mpc/ocp_qp_builder.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "host_sim/controllers/ipopt_controller.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "host_sim/controllers/registry.hpp"
#include "host_sim/instances/landing_f64.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/landing_envelope.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::verify {

namespace {

using Sqp = mpc::SqpSolver<double, ipopt::Dims>;
using Flight = app::FlightController<double, ipopt::Dims>;
// Called at a sample tick with the sample state and a copy of the RTI solver holding its plan at that state.
// x: the OCP's state at the sample (the measurement and the command in flight, mpc/ocp_model.hpp).
using SampleFn = std::function<void(double t, const ipopt::State& x, Sqp& plan, const std::string& rti_status)>;

std::uint64_t steady_ns(void*) {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count());
}

// The firmware RTI flight controller (the "rti" controller's configuration) that, at the given tick times,
// hands a copy of its solver, advanced by the RTI feedback at the measured state, to `on_sample`.
class SamplingRti final : public sim::Controller {
 public:
  SamplingRti(std::vector<double> times, SampleFn on_sample)
      : times_(std::move(times)), on_sample_(std::move(on_sample)), fc_(std::make_unique<Flight>()) {}

  void reset(const sim::Scenario& scenario) override {
    const mpc::OcpConfig<double> ocp = sim::ocp_config_from_scenario<double>(scenario, true);
    app::ControllerSettings<double> settings;
    settings.mode = app::SolverMode::RealTimeIteration;
    settings.tick = 1.0 / scenario.simulation.rate_hz;
    init_iterations_ = settings.init_sqp_iterations;
    MonotonicClock clock;
    clock.now_ns = &steady_ns;
    fc_->configure(ocp, mpc::SqpSettings<double>{}, settings, clock);
    (void)fc_->initialize(scenario.initial.state, settings.init_sqp_iterations);  // as the "rti" controller
    next_ = 0;
  }

  sim::ControllerOutput step(double t, const Vec6& measurement) override {
    if (next_ < times_.size() && t >= times_[next_] - 1e-9) {
      ++next_;
      auto plan = std::make_unique<Sqp>(fc_->solver());
      const ipopt::State x = fc_->ocp_state(measurement);
      mpc::SqpStatus st = plan->feedback(x);  // what the controller does at this tick
      plan->apply_feedback_correction();      // the whole plan, not only its first input
      if (!mpc::usable(st)) {  // first tick (or no prepared plan): the controller's cold start
        plan->cold_start(x);
        st = plan->solve(x, init_iterations_);
      }
      on_sample_(t, x, *plan, mpc::to_string(st));
    }
    const app::ControlOutput<double> o = fc_->step(measurement);
    sim::ControllerOutput out;
    out.thrust = o.command.thrust;
    out.nozzle = o.command.nozzle;
    out.status = app::to_string(o.status);
    out.iterations = o.telemetry.qp_iterations;
    out.solve_us = static_cast<double>(o.telemetry.feedback_ns) * 1e-3;
    out.predicted_next = o.telemetry.predicted_next;
    out.cost = o.telemetry.cost;
    out.kkt = o.telemetry.kkt;
    return out;
  }

  std::string name() const override { return "rti"; }
  bool done() const { return next_ >= times_.size(); }

 private:
  std::vector<double> times_;
  std::size_t next_ = 0;
  SampleFn on_sample_;
  int init_iterations_ = 30;
  std::unique_ptr<Flight> fc_;  // large: off the stack
};

// Both solvers from the plan held by `plan` at x0.
SampleResult compare(const mpc::OcpConfig<double>& config, ipopt::IpoptLandingSolver& reference,
                     const ipopt::State& x0, Sqp& plan, const VerifyOptions& options) {
  SampleResult r;
  r.x0 = mpc::OcpModel<double, ipopt::Dims>::vehicle(x0);
  ipopt::StateTrajectory x_guess = plan.states();
  const ipopt::InputTrajectory u_guess = plan.inputs();
  x_guess[0] = x0;
  if (options.sqp_kkt_tolerance > 0.0) {
    mpc::SqpSettings<double> s = plan.settings();
    s.kkt_tolerance = options.sqp_kkt_tolerance;
    s.full_qp_tolerance = 0.01 * options.sqp_kkt_tolerance;
    plan.set_settings(s);
  }
  auto cross = std::make_unique<Sqp>(plan);  // for the cross-check (configuration and settings of the plan)

  const auto t0 = std::chrono::steady_clock::now();
  const mpc::SqpStatus st = plan.solve(x0, options.sqp_max_iterations);
  const auto t1 = std::chrono::steady_clock::now();
  r.sqp_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
  r.sqp_status = mpc::to_string(st);
  r.sqp_converged = st == mpc::SqpStatus::Solved;
  r.sqp_iterations = plan.stats().sqp_iterations;
  r.sqp_qp_iterations = plan.stats().qp_iterations;
  r.sqp_kkt = plan.stats().kkt;
  const ipopt::StateTrajectory& xs = plan.states();
  const ipopt::InputTrajectory& us = plan.inputs();

  const ipopt::IpoptResult ip = reference.solve(x0, x_guess, u_guess);
  r.ipopt_status = ip.status;
  r.ipopt_converged = ip.solved;
  r.ipopt_iterations = ip.iterations;
  r.ipopt_kkt = ip.kkt_error;
  r.ipopt_dual_inf = ip.dual_inf;
  r.ipopt_constr_viol = ip.constr_viol;
  r.ipopt_compl = ip.complementarity;
  r.ipopt_us = ip.solve_us;

  // J of both with the same function and data (the SQP's constraint data).
  r.sqp_cost = mpc::nlp_objective<double, ipopt::Dims>(config, plan.qp_data(), xs, us);
  r.ipopt_cost = mpc::nlp_objective<double, ipopt::Dims>(config, plan.qp_data(), ip.x, ip.u);
  const Vec2 range(config.vehicle.thrust_max - config.vehicle.thrust_min, 2.0 * config.vehicle.nozzle_max);
  for (std::size_t k = 0; k < ipopt::kNodes; ++k) {
    r.du_rel = std::fmax(r.du_rel, (us[k] - ip.u[k]).cwiseAbs().cwiseQuotient(range).maxCoeff());
  }
  for (std::size_t k = 0; k <= ipopt::kNodes; ++k) r.dx_max = std::fmax(r.dx_max, (xs[k] - ip.x[k]).cwiseAbs().maxCoeff());
  const model::ModelParams<double> p = model::model_parameters(config.vehicle);
  for (std::size_t k = 0; k < ipopt::kNodes; ++k) {
    const auto step = [&](const ipopt::State& xk, const Vec2& uk) {
      return mpc::OcpModel<double, ipopt::Dims>::step<ipopt::Dims::substeps>(xk, uk, p, config.interval);
    };
    r.sqp_defect = std::fmax(r.sqp_defect, (step(xs[k], us[k]) - xs[k + 1]).cwiseAbs().maxCoeff());
    r.ipopt_defect = std::fmax(r.ipopt_defect, (step(ip.x[k], ip.u[k]) - ip.x[k + 1]).cwiseAbs().maxCoeff());
  }
  const double cost_scale = std::fmax(1.0, std::fabs(r.ipopt_cost));
  r.cost_rel = std::fabs(r.sqp_cost - r.ipopt_cost) / cost_scale;
  if (!std::isfinite(r.du_rel)) r.du_rel = std::numeric_limits<double>::infinity();
  if (!std::isfinite(r.cost_rel)) r.cost_rel = std::numeric_limits<double>::infinity();
  r.agree = r.du_rel <= options.du_tolerance && r.cost_rel <= options.cost_tolerance;

  if (r.ipopt_converged) {
    cross->set_iterate(ip.x, ip.u);
    if (ip.multipliers) {
      cross->set_multipliers(*ip.multipliers);
      r.cross_start_kkt = cross->kkt_residual_at(*ip.multipliers).max();
    }
    r.cross_status = mpc::to_string(cross->solve(x0, options.sqp_max_iterations));
    r.cross_iterations = cross->stats().sqp_iterations;
    for (std::size_t k = 0; k < ipopt::kNodes; ++k) {
      r.cross_du_rel =
          std::fmax(r.cross_du_rel, (cross->inputs()[k] - ip.u[k]).cwiseAbs().cwiseQuotient(range).maxCoeff());
    }
    const double j_cross = mpc::nlp_objective<double, ipopt::Dims>(config, cross->qp_data(), cross->states(),
                                                                     cross->inputs());
    r.cross_cost_rel = std::fabs(j_cross - r.ipopt_cost) / cost_scale;
    if (!std::isfinite(r.cross_du_rel)) r.cross_du_rel = std::numeric_limits<double>::infinity();
    if (!std::isfinite(r.cross_cost_rel)) r.cross_cost_rel = std::numeric_limits<double>::infinity();
    r.cross_agree = r.cross_status == "solved" && r.cross_du_rel <= options.du_tolerance &&
                    r.cross_cost_rel <= options.cost_tolerance;
  } else {
    r.cross_status = "not_run";
  }

  // Cross-certification, no worse minimum, same minimum.
  r.active = compare_active_sets(plan.qp_data(), xs, us, ip.x, ip.u, options.activity_tolerance,
                                 options.near_tolerance);
  const auto sqp_multipliers = std::make_unique<qp::OcpQpSolution<double, ipopt::Dims::Qp>>(plan.qp_solution());
  r.sqp_by_ipopt = reference.nlp_error_at(xs, us, *sqp_multipliers);  // the sample's problem: solved last
  r.sqp_qp_multipliers_kkt = plan.kkt_residual_at(*sqp_multipliers).max();
  // Both tests at the certification level (1e-8, the flight SQP's tolerance), below which both solutions were
  // computed (Ipopt to tol 1e-10, the SQP to options.sqp_kkt_tolerance, 1e-12): the two measures scale differently
  // (Ipopt's scales the objective to a gradient of 100 and keeps the constraint violation absolute, the SQP's
  // is relative to the gradient and state scales, mpc/ocp_kkt.hpp), so a solution just inside one tolerance
  // can miss the other's by its precision alone.
  const double certify_tol = options.certify_tolerance;
  r.sqp_by_ipopt_passed = r.sqp_converged && r.sqp_by_ipopt.error <= certify_tol;
  r.ipopt_by_sqp_passed = r.ipopt_converged && ip.multipliers != nullptr && r.cross_start_kkt <= certify_tol;
  r.cross_certified = r.sqp_by_ipopt_passed && r.ipopt_by_sqp_passed;
  r.no_worse = r.sqp_converged &&
               (!r.ipopt_converged || r.sqp_cost <= r.ipopt_cost + options.no_worse_tolerance * cost_scale);
  r.same_minimum = r.sqp_converged && r.ipopt_converged && r.active.same() && r.du_rel <= options.basin_du_rel;
  r.lower_cost = r.cost_rel <= options.cost_tolerance ? "equal" : (r.sqp_cost < r.ipopt_cost ? "sqp" : "ipopt");
  if (r.agree) {
    r.verdict = "agree";
  } else if (!r.ipopt_converged) {
    r.verdict = "ipopt_not_converged";
  } else if (!r.sqp_converged) {
    r.verdict = "sqp_not_converged";
  } else if (r.cross_agree) {
    r.verdict = "local_minima";
  } else {
    r.verdict = "disagree";
  }
  return r;
}

// Flies the RTI closed loop of `scenario` and compares at `times`; results in tick order.
std::vector<SampleResult> sample_run(const sim::Scenario& scenario, const std::vector<double>& times,
                                     ipopt::IpoptLandingSolver& reference, const VerifyOptions& options,
                                     const std::string& kind, const std::string& label) {
  const mpc::OcpConfig<double> config = sim::ocp_config_from_scenario<double>(scenario, true);
  std::vector<SampleResult> out;
  SamplingRti rti(times, [&](double t, const ipopt::State& x, Sqp& plan, const std::string& rti_status) {
    SampleResult r = compare(config, reference, x, plan, options);
    r.kind = kind;
    char buf[64];
    std::snprintf(buf, sizeof buf, "t=%.2f", t);
    r.label = label.empty() ? std::string(buf) : label;
    r.t = t;
    r.rti_status = rti_status;
    if (options.progress) {
      char line[256];
      std::snprintf(line, sizeof line, "verify: %-10s %-12s du_rel %.2e cost_rel %.2e sqp %s (%d it) ipopt %s (%d it)",
                    r.kind.c_str(), r.label.c_str(), r.du_rel, r.cost_rel, r.sqp_status.c_str(), r.sqp_iterations,
                    r.ipopt_status.c_str(), r.ipopt_iterations);
      options.progress(line);
    }
    out.push_back(std::move(r));
  });
  std::unique_ptr<sim::Plant> plant = sim::make_plant("rk4", scenario);
  sim::SimulationOptions so;
  so.record_log = false;
  sim::simulate(scenario, rti, *plant, so);
  return out;
}

sim::Scenario scenario_from(const sim::Scenario& base, const Vec6& start, double t_max) {
  sim::Scenario s = base;
  s.initial.state = start;
  s.simulation.t_max = t_max;
  return s;
}

// n indices spread evenly over [0, count).
std::vector<std::size_t> spread(std::size_t count, std::size_t n) {
  std::vector<std::size_t> idx;
  if (n >= count) {
    for (std::size_t i = 0; i < count; ++i) idx.push_back(i);
    return idx;
  }
  for (std::size_t i = 0; i < n; ++i) {
    idx.push_back(n == 1 ? 0 : (i * (count - 1)) / (n - 1));
  }
  return idx;
}

double median(std::vector<double> v) { return sim::compute_stats(std::move(v)).median; }

}  // namespace

std::vector<std::pair<std::string, Vec6>> envelope_points(const VerifyOptions& options) {
  const auto& lo = sim::kLandingEnvelope.low;  // x0, y0, alpha0, vx0, vy0, alpha_rate0
  const auto& hi = sim::kLandingEnvelope.high;
  std::vector<std::pair<std::string, Vec6>> pts;
  if (options.envelope_corners) {
    for (int c = 0; c < 64; ++c) {
      Vec6 x;
      for (int i = 0; i < 6; ++i) {
        const auto j = static_cast<std::size_t>(i);
        x[i] = ((c >> i) & 1) != 0 ? hi[j] : lo[j];
      }
      pts.emplace_back("corner " + std::to_string(c), x);
    }
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int j = 0; j < options.envelope_random; ++j) {
    Vec6 x;
    for (int i = 0; i < 6; ++i) {
      const auto c = static_cast<std::size_t>(i);
      x[i] = lo[c] + (hi[c] - lo[c]) * unit(rng);
    }
    pts.emplace_back("random " + std::to_string(j), x);
  }
  return pts;
}

SampleResult verify_from(const sim::Scenario& scenario, const Vec6& start, double lead, const VerifyOptions& options,
                         const std::string& kind, const std::string& label) {
  const mpc::OcpConfig<double> config = sim::ocp_config_from_scenario<double>(scenario, true);
  ipopt::IpoptLandingSolver reference(config, options.ipopt);
  const double tick = 1.0 / scenario.simulation.rate_hz;
  const double t_sample = std::round(lead / tick) * tick;
  std::vector<SampleResult> r = sample_run(scenario_from(scenario, start, t_sample + 1.5 * tick), {t_sample},
                                           reference, options, kind, label);
  if (r.empty()) {
    SampleResult none;
    none.kind = kind;
    none.label = label;
    none.x0 = start;
    none.sqp_status = none.ipopt_status = "not_reached";  // the run ended before the sample time
    return none;
  }
  return r.front();
}

VerifyReport run_verify(const sim::Scenario& scenario, const VerifyOptions& options) {
  VerifyReport rep;
  rep.scenario = scenario.name;
  rep.options = options;
  const mpc::OcpConfig<double> config = sim::ocp_config_from_scenario<double>(scenario, true);
  ipopt::IpoptLandingSolver reference(config, options.ipopt);
  const double tick = 1.0 / scenario.simulation.rate_hz;

  // Sample times along the scenario's own landing: every trajectory_every seconds up to t_max.
  const double t_max = scenario.simulation.t_max > 0.0 ? scenario.simulation.t_max : scenario.touchdown.t_max;
  std::vector<double> times;
  for (double t = options.trajectory_every; t < t_max; t += options.trajectory_every) {
    times.push_back(std::round(t / tick) * tick);
  }
  std::vector<std::pair<std::string, Vec6>> env = envelope_points(options);
  if (options.max_samples > 0) {
    const auto cap = static_cast<std::size_t>(options.max_samples);
    // Landing ends before t_max: count the reached times with a plain run first.
    std::size_t reached = 0;
    {
      SamplingRti probe(times, [&](double, const ipopt::State&, Sqp&, const std::string&) { ++reached; });
      std::unique_ptr<sim::Plant> plant = sim::make_plant("rk4", scenario);
      sim::SimulationOptions so;
      so.record_log = false;
      sim::simulate(scenario, probe, *plant, so);
    }
    const std::size_t n_traj = std::min(reached, env.empty() ? cap : (cap + 1) / 2);
    std::vector<double> kept;
    for (std::size_t i : spread(reached, n_traj)) kept.push_back(times[i]);
    times = kept;
    std::vector<std::pair<std::string, Vec6>> env_kept;
    for (std::size_t i : spread(env.size(), cap - n_traj)) env_kept.push_back(env[i]);
    env = env_kept;
  }
  if (!times.empty()) {
    std::vector<SampleResult> traj = sample_run(scenario, times, reference, options, "trajectory", "");
    for (SampleResult& r : traj) rep.samples.push_back(std::move(r));
  }
  const double t_sample = std::round(options.envelope_lead / tick) * tick;
  for (const auto& [label, start] : env) {
    const std::string kind = label.rfind("corner", 0) == 0 ? "corner" : "random";
    std::vector<SampleResult> r = sample_run(scenario_from(scenario, start, t_sample + 1.5 * tick), {t_sample},
                                             reference, options, kind, label);
    for (SampleResult& s : r) rep.samples.push_back(std::move(s));
  }

  std::vector<double> sqp_us;
  std::vector<double> ipopt_us;
  for (const SampleResult& s : rep.samples) {
    rep.agree += s.agree ? 1 : 0;
    rep.local_minima += s.verdict == "local_minima" ? 1 : 0;
    rep.ipopt_lower += (s.verdict == "local_minima" && s.lower_cost == "ipopt") ? 1 : 0;
    rep.disagree += s.verdict == "disagree" ? 1 : 0;
    rep.sqp_converged += s.sqp_converged ? 1 : 0;
    rep.ipopt_converged += s.ipopt_converged ? 1 : 0;
    rep.cross_certified += s.cross_certified ? 1 : 0;
    rep.no_worse += s.no_worse ? 1 : 0;
    rep.same_minimum += s.same_minimum ? 1 : 0;
    rep.same_minimum_agree += (s.same_minimum && s.agree) ? 1 : 0;
    rep.max_du_rel = std::fmax(rep.max_du_rel, s.du_rel);
    rep.max_cost_rel = std::fmax(rep.max_cost_rel, s.cost_rel);
    sqp_us.push_back(s.sqp_us);
    ipopt_us.push_back(s.ipopt_us);
  }
  rep.sqp_us_median = median(sqp_us);
  rep.ipopt_us_median = median(ipopt_us);
  if (options.closed_loop) rep.closed_loop = compare_closed_loop(scenario, options.ipopt);
  return rep;
}

ClosedLoopComparison compare_closed_loop(const sim::Scenario& scenario, const ipopt::IpoptOptions& options) {
  ClosedLoopComparison c;
  std::unique_ptr<sim::Controller> rti = sim::make_controller("rti", scenario);
  std::unique_ptr<sim::Controller> ip = sim::make_ipopt_controller(scenario, options);
  std::unique_ptr<sim::Plant> plant_a = sim::make_plant("rk4", scenario);
  std::unique_ptr<sim::Plant> plant_b = sim::make_plant("rk4", scenario);
  sim::SimulationOptions so;
  so.controller_name = "rti";
  const sim::SimulationResult a = sim::simulate(scenario, *rti, *plant_a, so);
  so.controller_name = "ipopt";
  const sim::SimulationResult b = sim::simulate(scenario, *ip, *plant_b, so);
  c.rti = a.report;
  c.ipopt = b.report;
  const std::size_t n = std::min(a.log.size(), b.log.size());
  std::vector<double> ra;
  std::vector<double> rb;
  std::vector<double> it;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (a.log[i].state.head<2>() - b.log[i].state.head<2>()).norm();
    if (d > c.max_position_deviation) {
      c.max_position_deviation = d;
      c.max_deviation_t = a.log[i].t;
    }
  }
  for (const sim::TickRecord& r : a.log) ra.push_back(r.solver_us);
  for (const sim::TickRecord& r : b.log) {
    rb.push_back(r.solver_us);
    it.push_back(r.iterations);
  }
  c.rti_solve_us = sim::compute_stats(ra);
  c.ipopt_solve_us = sim::compute_stats(rb);
  c.ipopt_iterations = sim::compute_stats(it);
  c.median_ratio = c.rti_solve_us.median > 0.0 ? c.ipopt_solve_us.median / c.rti_solve_us.median : 0.0;
  c.max_ratio = c.rti_solve_us.max > 0.0 ? c.ipopt_solve_us.max / c.rti_solve_us.max : 0.0;
  return c;
}

namespace {

nlohmann::ordered_json stats_json(const sim::SampleStats& s) {
  return {{"median", s.median}, {"p99", s.p99}, {"max", s.max}, {"min", s.min}, {"mean", s.mean},
          {"count", s.count}};
}

nlohmann::ordered_json num(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json to_json(const SampleResult& s) {
  nlohmann::ordered_json j;
  j["kind"] = s.kind;
  j["label"] = s.label;
  j["t"] = s.t;
  j["x0"] = {s.x0[0], s.x0[1], s.x0[2], s.x0[3], s.x0[4], s.x0[5]};
  j["agree"] = s.agree;
  j["du_rel"] = num(s.du_rel);
  j["cost_rel"] = num(s.cost_rel);
  j["dx_max"] = num(s.dx_max);
  j["rti_status"] = s.rti_status;
  j["verdict"] = s.verdict;
  j["lower_cost"] = s.lower_cost;
  j["cross"] = {{"start_kkt", num(s.cross_start_kkt)}, {"status", s.cross_status}, {"iterations", s.cross_iterations}, {"du_rel", num(s.cross_du_rel)},
                {"cost_rel", num(s.cross_cost_rel)}, {"agree", s.cross_agree}};
  const ipopt::NlpError& e = s.sqp_by_ipopt;
  j["certified"] = {{"sqp_by_ipopt", {{"error", num(e.error)}, {"passed", s.sqp_by_ipopt_passed},
                                      {"dual_inf", num(e.dual_inf)}, {"constr_viol", num(e.constr_viol)},
                                      {"complementarity", num(e.complementarity)}, {"s_d", num(e.s_d)},
                                      {"s_c", num(e.s_c)}, {"sqp_kkt", num(s.sqp_qp_multipliers_kkt)}}},
                    {"ipopt_by_sqp", {{"kkt", num(s.cross_start_kkt)}, {"passed", s.ipopt_by_sqp_passed}}},
                    {"both", s.cross_certified}};
  j["no_worse"] = s.no_worse;
  j["active_set"] = {{"sqp", s.active.active_a}, {"ipopt", s.active.active_b}, {"only_sqp", s.active.only_a},
                     {"only_ipopt", s.active.only_b}, {"same", s.active.same()}};
  j["same_minimum"] = s.same_minimum;
  j["sqp"] = {{"status", s.sqp_status}, {"converged", s.sqp_converged}, {"iterations", s.sqp_iterations},
              {"qp_iterations", s.sqp_qp_iterations}, {"kkt", num(s.sqp_kkt)}, {"cost", num(s.sqp_cost)},
              {"max_defect", num(s.sqp_defect)}, {"us", s.sqp_us}};
  j["ipopt"] = {{"status", s.ipopt_status}, {"converged", s.ipopt_converged}, {"iterations", s.ipopt_iterations},
                {"kkt", num(s.ipopt_kkt)}, {"dual_inf", num(s.ipopt_dual_inf)},
                {"constr_viol", num(s.ipopt_constr_viol)}, {"complementarity", num(s.ipopt_compl)},
                {"cost", num(s.ipopt_cost)}, {"max_defect", num(s.ipopt_defect)}, {"us", s.ipopt_us}};
  return j;
}

nlohmann::ordered_json to_json(const VerifyReport& r) {
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["samples"] = r.samples.size();
  j["agree"] = r.agree;
  j["local_minima"] = r.local_minima;
  j["local_minima_ipopt_lower"] = r.ipopt_lower;
  j["disagree"] = r.disagree;
  j["max_du_rel"] = num(r.max_du_rel);
  j["max_cost_rel"] = num(r.max_cost_rel);
  j["sqp_us_median"] = r.sqp_us_median;
  j["ipopt_us_median"] = r.ipopt_us_median;
  j["sqp_converged"] = r.sqp_converged;
  j["ipopt_converged"] = r.ipopt_converged;
  j["cross_certified"] = r.cross_certified;
  j["no_worse"] = r.no_worse;
  j["same_minimum"] = r.same_minimum;
  j["same_minimum_agree"] = r.same_minimum_agree;
  j["tolerances"] = {{"du_rel", r.options.du_tolerance},
                     {"cost_rel", r.options.cost_tolerance},
                     {"sqp_kkt", r.options.effective_sqp_kkt_tolerance()},
                     {"certify", r.options.certify_tolerance},
                     {"no_worse_cost_rel", r.options.no_worse_tolerance},
                     {"activity", r.options.activity_tolerance},
                     {"near", r.options.near_tolerance},
                     {"same_minimum_du_rel", r.options.basin_du_rel}};
  const ipopt::IpoptOptions& o = r.options.ipopt;
  j["ipopt_options"] = {{"linear_solver", o.linear_solver}, {"mumps_mem_percent", o.mumps_mem_percent}, {"nlp_scaling_method", o.nlp_scaling_method}, {"tol", o.tol}, {"constr_viol_tol", o.constr_viol_tol},
                        {"compl_inf_tol", o.compl_inf_tol}, {"dual_inf_tol", o.dual_inf_tol},
                        {"acceptable_iter", 0}, {"max_iter", o.max_iter}, {"warm_start", o.warm_start},
                        {"bound_push", o.warm_start ? o.warm_bound_push : 0.01},
                        {"mu_init", o.warm_start ? o.warm_mu_init : 0.1},
                        {"bound_relax_factor", o.bound_relax_factor}};
  j["sqp_max_iterations"] = r.options.sqp_max_iterations;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const SampleResult& s : r.samples) rows.push_back(to_json(s));
  j["samples_detail"] = rows;
  if (r.closed_loop) {
    const ClosedLoopComparison& c = *r.closed_loop;
    j["closed_loop"] = {{"rti_outcome", to_string(c.rti.outcome)},
                        {"ipopt_outcome", to_string(c.ipopt.outcome)},
                        {"rti_ticks", c.rti.ticks},
                        {"ipopt_ticks", c.ipopt.ticks},
                        {"max_position_deviation", c.max_position_deviation},
                        {"max_deviation_t", c.max_deviation_t},
                        {"rti_solve_us", stats_json(c.rti_solve_us)},
                        {"ipopt_solve_us", stats_json(c.ipopt_solve_us)},
                        {"ipopt_iterations", stats_json(c.ipopt_iterations)},
                        {"median_ratio", c.median_ratio},
                        {"max_ratio", c.max_ratio},
                        {"rti_status_counts", c.rti.status_counts},
                        {"ipopt_status_counts", c.ipopt.status_counts}};
  } else {
    j["closed_loop"] = nullptr;
  }
  return j;
}

std::string to_table(const VerifyReport& r) {
  std::ostringstream os;
  char line[512];
  std::snprintf(line, sizeof line, "%-10s %-10s %8s %10s %10s %-18s %4s %9s %10s %-14s %4s %9s %10s %s\n", "kind",
                "label", "t [s]", "du_rel", "cost_rel", "sqp status", "it", "sqp kkt", "sqp us", "ipopt status", "it",
                "ipopt kkt", "ipopt us", "verdict");
  os << line;
  for (const SampleResult& s : r.samples) {
    std::snprintf(line, sizeof line, "%-10s %-10s %8.2f %10.2e %10.2e %-18s %4d %9.1e %10.0f %-14s %4d %9.1e %10.0f %s\n",
                  s.kind.c_str(), s.label.c_str(), s.t, s.du_rel, s.cost_rel, s.sqp_status.c_str(), s.sqp_iterations,
                  s.sqp_kkt, s.sqp_us, s.ipopt_status.c_str(), s.ipopt_iterations, s.ipopt_kkt, s.ipopt_us,
                  (s.verdict + (s.verdict == "local_minima" ? " (" + s.lower_cost + " lower)" : "")).c_str());
    os << line;
  }
  std::snprintf(line, sizeof line,
                "\nsamples %zu  agree %d  local minima %d (ipopt lower %d)  disagree %d  sqp converged %d  "
                "ipopt converged %d  cross certified %d  no worse %d  same minimum %d (agree %d)  "
                "max_du_rel %.3e  max_cost_rel %.3e  sqp_us_median %.0f  ipopt_us_median %.0f\n",
                r.samples.size(), r.agree, r.local_minima, r.ipopt_lower, r.disagree, r.sqp_converged,
                r.ipopt_converged, r.cross_certified, r.no_worse, r.same_minimum, r.same_minimum_agree,
                r.max_du_rel, r.max_cost_rel, r.sqp_us_median, r.ipopt_us_median);
  os << line;
  if (r.closed_loop) {
    const ClosedLoopComparison& c = *r.closed_loop;
    std::snprintf(line, sizeof line,
                  "closed loop: rti %s (%lld ticks), ipopt %s (%lld ticks), max position deviation %.4g m at t=%.2f s\n"
                  "  solve us  rti   median %.0f  p99 %.0f  max %.0f\n"
                  "  solve us  ipopt median %.0f  p99 %.0f  max %.0f  (ratio median %.1f, max %.1f)\n",
                  to_string(c.rti.outcome), static_cast<long long>(c.rti.ticks),
                  to_string(c.ipopt.outcome), static_cast<long long>(c.ipopt.ticks),
                  c.max_position_deviation, c.max_deviation_t, c.rti_solve_us.median, c.rti_solve_us.p99,
                  c.rti_solve_us.max, c.ipopt_solve_us.median, c.ipopt_solve_us.p99, c.ipopt_solve_us.max,
                  c.median_ratio, c.max_ratio);
    os << line;
  }
  return os.str();
}

}  // namespace rocket::verify
