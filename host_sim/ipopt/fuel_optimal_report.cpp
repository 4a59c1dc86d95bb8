#include "host_sim/ipopt/fuel_optimal_report.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "host_sim/common/format.hpp"
#include "host_sim/ipopt/fuel_optimal_guess.hpp"

namespace rocket::ipopt {
namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

nlohmann::ordered_json number_or_null(bool present, double v) {
  return present ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json constraints_json(const FuelOptimalProblem& p) {
  return {{"thrust_min", p.thrust_min},
          {"thrust_max", p.thrust_max},
          {"nozzle_max", p.nozzle_max},
          {"alpha_max", p.alpha_max},
          {"ground_row", p.ground_row},
          {"sink_rate_row", p.sink_rate_row},
          {"sink_rate_gain", number_or_null(p.sink_rate_row, p.sink_rate_gain)},
          {"sink_rate_min", number_or_null(p.sink_rate_row, p.sink_rate_min)},
          {"glide_slope_rows", p.glide_slope_rows},
          {"glide_slope", number_or_null(p.glide_slope_rows, p.glide_slope)},
          {"glide_offset", number_or_null(p.glide_slope_rows, p.glide_offset)},
          {"lateral_speed_rows", p.lateral_speed_rows},
          {"lateral_speed_gain", number_or_null(p.lateral_speed_rows, p.lateral_speed_gain)},
          {"lateral_speed_min", number_or_null(p.lateral_speed_rows, p.lateral_speed_min)},
          {"touchdown_vy", p.touchdown_vy},
          {"t_lower", p.t_lower},
          {"t_upper", p.t_upper}};
}

// The fields of one result; figures only for a converged solve.
nlohmann::ordered_json result_json(const FuelOptimalProblem& p, const FuelOptimalResult& r, const TouchdownCheck& td) {
  nlohmann::ordered_json j;
  j["fuel_impulse"] = number_or_null(r.solved, r.fuel_impulse);
  j["touchdown_t"] = number_or_null(r.solved, r.touchdown_t);
  j["status"] = r.status;
  j["solved"] = r.solved;
  j["thrust_max_used"] = p.thrust_max;
  j["iterations"] = r.iterations;
  j["wall_s"] = r.wall_s;
  j["attempts"] = r.attempts;
  j["start"] = r.start;
  j["momentum_bound"] = number_or_null(r.solved, r.momentum_bound);
  j["max_defect"] = r.max_defect;
  j["min_corner_height"] = r.min_corner_height;
  j["constr_viol"] = r.constr_viol;
  j["dual_inf"] = r.dual_inf;
  j["kkt_error"] = r.kkt_error;
  j["nlp_variables"] = r.variables;
  j["nlp_constraints"] = r.constraints;
  j["touchdown"] = r.solved ? nlohmann::ordered_json{{"x_err", td.x_err},
                                                     {"vx", td.vx},
                                                     {"vy", td.vy},
                                                     {"alpha", td.alpha},
                                                     {"alpha_rate", td.alpha_rate},
                                                     {"within_tolerances", td.within_tolerances}}
                            : nlohmann::ordered_json(nullptr);
  j["problem"] = constraints_json(p);
  return j;
}

std::string describe(const FuelOptimalProblem& p) {
  std::string s = "thrust <= " + sim::format_short(p.thrust_max, 6) + " N, |alpha| <= " +
                  sim::format_short(p.alpha_max, 4) + " rad";
  if (p.sink_rate_row) s += ", sink-rate row";
  if (p.ground_row) s += ", y >= 0";
  if (p.glide_slope_rows) s += ", glide slope";
  if (p.lateral_speed_rows) s += ", lateral speed";
  return s;
}

void print_result(std::ostream& out, const char* label, const FuelOptimalProblem& p, const FuelOptimalResult& r) {
  out << label << std::string(12 - std::strlen(label), ' ');
  if (r.solved) {
    out << "fuel_impulse " << fmt("%.1f", r.fuel_impulse) << " N s    touchdown_t " << fmt("%.3f", r.touchdown_t)
        << " s    ";
  } else {
    out << "no solution    ";
  }
  out << "status " << r.status << "    (" << describe(p) << ")    " << r.iterations << " iterations";
  if (r.attempts > 1) out << " (" << r.attempts << " starts)";
  out << "    " << fmt("%.2f", r.wall_s) << " s\n";
}

template <class Writer>
void write_file(const std::filesystem::path& path, Writer&& writer) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for writing: " + std::strerror(errno));
  writer(out);
  out.flush();
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

void write_trajectory_csv(std::ostream& out, const FuelOptimalTrajectory& t) {
  using sim::format_double;
  out << "t,x,y,alpha,vx,vy,alpha_rate,thrust,nozzle\n";
  const double h = t.interval();
  for (std::size_t k = 0; k < t.x.size(); ++k) {
    out << format_double(h * static_cast<double>(k));
    for (int i = 0; i < model::kNx; ++i) out << ',' << format_double(t.x[k][i]);
    if (k < t.u.size()) {
      out << ',' << format_double(t.u[k][gen::kThrust]) << ',' << format_double(t.u[k][gen::kNozzle]) << '\n';
    } else {
      out << ",,\n";
    }
  }
}

}  // namespace

TouchdownCheck check_touchdown(const FuelOptimalProblem& p, const FuelOptimalResult& r,
                               const sim::TouchdownConfig& tol) {
  TouchdownCheck c;
  const model::State<double>& xN = r.trajectory.x.back();
  c.x_err = xN[gen::kX] - p.pad_x;
  c.vx = xN[gen::kVx];
  c.vy = xN[gen::kVy];
  c.alpha = xN[gen::kAlpha];
  c.alpha_rate = xN[gen::kAlphaRate];
  c.within_tolerances = std::fabs(c.x_err) <= tol.x_err && std::fabs(c.vx) <= tol.vx && std::fabs(c.vy) <= tol.vy &&
                        std::fabs(c.alpha) <= tol.alpha && std::fabs(c.alpha_rate) <= tol.alpha_rate &&
                        r.touchdown_t <= tol.t_max;
  return c;
}

FuelOptimalReport run_fuel_optimal(const sim::Scenario& scenario, const std::string& scenario_file, int nodes,
                                   const std::function<void(const std::string&)>& progress) {
  FuelOptimalReport rep;
  rep.scenario = scenario.name;
  rep.scenario_file = scenario_file;
  rep.nodes = nodes;
  rep.substeps = kFuelOptimalSubsteps;
  rep.tolerances = scenario.touchdown;
  rep.options = fuel_optimal_ipopt_options();
  rep.margin_problem = margin_problem(scenario, nodes);
  rep.bare_problem = bare_problem(scenario, nodes);
  rep.flight_rows_problem = flight_rows_problem(scenario, nodes);
  for (const FuelOptimalProblem* p : {&rep.margin_problem, &rep.bare_problem, &rep.flight_rows_problem}) {
    const std::string why = check_problem(*p);
    if (!why.empty()) throw std::invalid_argument(why);
  }
  const auto t0 = std::chrono::steady_clock::now();
  // One solve from `start`; a later attempt replaces the result when it converges to a lower fuel or the
  // kept one did not converge. Iterations and wall time add up over the attempts.
  const auto attempt = [&](const FuelOptimalProblem& p, FuelOptimalResult& kept, const FuelOptimalTrajectory& start,
                           const char* start_name) {
    FuelOptimalResult r = solve_fuel_optimal(p, start, rep.options);
    r.start = start_name;
    if (progress) {
      progress("rocketsim optimal: " + p.name + " from " + start_name + ": " + r.status + " after " +
               std::to_string(r.iterations) + " iterations");
    }
    r.attempts = kept.attempts + 1;
    r.iterations += kept.iterations;
    r.wall_s += kept.wall_s;
    const bool better = r.solved && (!kept.solved || r.fuel_impulse < kept.fuel_impulse);
    if (better || kept.attempts == 0) {
      kept = std::move(r);
    } else {
      kept.attempts = r.attempts;
      kept.iterations = r.iterations;
      kept.wall_s = r.wall_s;
    }
  };
  attempt(rep.bare_problem, rep.bare, free_fall_brake_guess(rep.bare_problem), "guess");
  attempt(rep.margin_problem, rep.margin, free_fall_brake_guess(rep.margin_problem), "guess");
  if (!rep.margin.solved && rep.bare.solved) attempt(rep.margin_problem, rep.margin, rep.bare.trajectory, "bare");
  // The margin problem's solution is feasible for the bare problem (a relaxation): a second bare start when
  // the first did not converge or found a local minimum above it.
  if (rep.margin.solved && (!rep.bare.solved || rep.bare.fuel_impulse > rep.margin.fuel_impulse)) {
    attempt(rep.bare_problem, rep.bare, rep.margin.trajectory, "optimal");
  }
  attempt(rep.flight_rows_problem, rep.flight_rows, free_fall_brake_guess(rep.flight_rows_problem), "guess");
  if (!rep.flight_rows.solved && rep.margin.solved) {
    attempt(rep.flight_rows_problem, rep.flight_rows, rep.margin.trajectory, "optimal");
  }
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.margin_touchdown = check_touchdown(rep.margin_problem, rep.margin, rep.tolerances);
  rep.bare_touchdown = check_touchdown(rep.bare_problem, rep.bare, rep.tolerances);
  rep.flight_rows_touchdown = check_touchdown(rep.flight_rows_problem, rep.flight_rows, rep.tolerances);
  return rep;
}

nlohmann::ordered_json to_json(const FuelOptimalReport& r) {
  nlohmann::ordered_json j = result_json(r.margin_problem, r.margin, r.margin_touchdown);
  nlohmann::ordered_json head;
  head["scenario"] = r.scenario;
  head["scenario_file"] = r.scenario_file.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.scenario_file);
  head["nodes"] = r.nodes;
  head["substeps"] = r.substeps;
  head["thrust_margin"] = kThrustMargin;
  head.update(j);
  head["bare"] = result_json(r.bare_problem, r.bare, r.bare_touchdown);
  head["flight_rows"] = result_json(r.flight_rows_problem, r.flight_rows, r.flight_rows_touchdown);
  head["wall_s_total"] = r.wall_s;
  head["ipopt_options"] = {{"tol", r.options.tol},
                           {"constr_viol_tol", r.options.constr_viol_tol},
                           {"compl_inf_tol", r.options.compl_inf_tol},
                           {"dual_inf_tol", r.options.dual_inf_tol},
                           {"max_iter", r.options.max_iter},
                           {"linear_solver", r.options.linear_solver},
                           {"hessian_approximation", "exact"}};
  return head;
}

void print_fuel_optimal_summary(std::ostream& out, const FuelOptimalReport& r) {
  out << "scenario    " << r.scenario << (r.scenario_file.empty() ? std::string(" (built-in)") : " (" + r.scenario_file + ")")
      << "    nodes " << r.nodes << "    RK4 substeps " << r.substeps << '\n';
  print_result(out, "optimal", r.margin_problem, r.margin);
  print_result(out, "bare", r.bare_problem, r.bare);
  print_result(out, "flight_rows", r.flight_rows_problem, r.flight_rows);
}

void write_fuel_optimal_outputs(const std::string& dir, const FuelOptimalReport& r) {
  const std::filesystem::path root(dir);
  std::error_code ec;
  std::filesystem::create_directories(root, ec);
  if (ec || !std::filesystem::is_directory(root)) {
    throw std::runtime_error(dir + ": cannot create output directory" + (ec ? ": " + ec.message() : std::string()));
  }
  if (r.margin.solved) {
    write_file(root / "optimal.csv", [&](std::ostream& out) { write_trajectory_csv(out, r.margin.trajectory); });
  }
  if (r.bare.solved) {
    write_file(root / "bare.csv", [&](std::ostream& out) { write_trajectory_csv(out, r.bare.trajectory); });
  }
  if (r.flight_rows.solved) {
    write_file(root / "flight_rows.csv",
               [&](std::ostream& out) { write_trajectory_csv(out, r.flight_rows.trajectory); });
  }
  write_file(root / "summary.json", [&](std::ostream& out) { out << to_json(r).dump(2) << '\n'; });
}

}  // namespace rocket::ipopt
