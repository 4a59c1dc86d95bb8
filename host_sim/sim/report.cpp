#include "host_sim/sim/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>

namespace rocket::sim {

SampleStats compute_stats(std::vector<double> samples) {
  SampleStats st;
  if (samples.empty()) {
    return st;
  }
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  st.count = static_cast<std::int64_t>(n);
  st.median = n % 2 == 1 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n)));
  st.p99 = samples[std::clamp<std::size_t>(rank, 1, n) - 1];
  st.max = samples.back();
  st.min = samples.front();
  st.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(n);
  return st;
}

namespace {

nlohmann::ordered_json stats_json(const SampleStats& st) {
  return nlohmann::ordered_json{{"median", st.median}, {"p99", st.p99},   {"max", st.max},
                                {"min", st.min},       {"mean", st.mean}, {"count", st.count}};
}

nlohmann::ordered_json vec_json(const Vec6& v) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    arr.push_back(v(i));  // NaN / inf become null
  }
  return arr;
}

}  // namespace

nlohmann::ordered_json to_json(const SimulationReport& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["scenario"] = r.scenario;
  j["scenario_file"] =
      r.scenario_file.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.scenario_file);
  j["controller"] = r.controller;
  j["plant"] = r.plant;
  j["outcome"] = to_string(r.outcome);
  j["outcome_detail"] = r.outcome_detail;
  j["failed_checks"] = r.failed_checks;
  if (r.touchdown) {
    const TouchdownReport& td = *r.touchdown;
    j["touchdown"] = nlohmann::ordered_json{{"t", td.t},   {"x", td.x},         {"vx", td.vx},
                                            {"vy", td.vy}, {"alpha", td.alpha}, {"alpha_rate", td.alpha_rate},
                                            {"y", td.y},   {"x_err", td.x_err}};
  } else {
    j["touchdown"] = nullptr;
  }
  j["min_height"] = r.min_height;
  j["ticks"] = r.ticks;
  j["command_bounds_violated"] = r.command_bounds_violated;
  j["nonfinite_commands"] = r.nonfinite_commands;
  j["plant_clamps"] = r.plant_clamps;
  j["overruns"] = r.overruns;
  j["upright_after_contact"] =
      r.upright_after_contact ? nlohmann::ordered_json(*r.upright_after_contact) : nlohmann::ordered_json(nullptr);
  j["thrust_impulse"] = r.thrust_impulse;
  j["fuel_impulse"] = r.thrust_impulse;
  j["nozzle_reversals"] = r.nozzle_reversals;
  j["nozzle_total_variation"] = r.nozzle_total_variation;
  j["qp_cap_ticks"] = r.qp_cap_ticks;
  j["fuel_used"] = r.fuel_used ? nlohmann::ordered_json(*r.fuel_used) : nlohmann::ordered_json(nullptr);
  j["solve_us"] = stats_json(r.solve_us);
  j["feedback_us"] = stats_json(r.feedback_us);
  j["prepare_us"] = stats_json(r.prepare_us);
  j["feedback_fallbacks"] = r.feedback_fallbacks;
  j["rti_refinements"] = r.rti_refinements;
  j["rti_refinements_discarded"] = r.rti_refinements_discarded;
  j["iterations"] = stats_json(r.iterations);
  j["status_counts"] = nlohmann::ordered_json::object();
  for (const auto& [status, count] : r.status_counts) {
    j["status_counts"][status] = count;
  }
  j["t_end"] = r.t_end;
  j["final_state"] = vec_json(r.final_state);
  j["final_x_err"] = r.final_x_err;
  j["tolerances"] = nlohmann::ordered_json{{"x_err", r.tolerances.x_err},
                                           {"vx", r.tolerances.vx},
                                           {"vy", r.tolerances.vy},
                                           {"alpha", r.tolerances.alpha},
                                           {"alpha_rate", r.tolerances.alpha_rate},
                                           {"t_max", r.tolerances.t_max},
                                           {"upright_time", r.tolerances.upright_time}};
  j["target_x"] = r.target_x;
  j["rate_hz"] = r.rate_hz;
  j["plant_step"] = r.plant_step;
  j["prediction_error_max"] =
      r.prediction_error_max ? vec_json(*r.prediction_error_max) : nlohmann::ordered_json(nullptr);
  if (r.estimator) {
    const EstimatorReport& e = *r.estimator;
    j["estimator"] = nlohmann::ordered_json{{"disturbance", {e.disturbance(0), e.disturbance(1), e.disturbance(2)}},
                                            {"mass", e.mass},
                                            {"plant_mass", e.plant_mass},
                                            {"corrections", e.corrections},
                                            {"nis_dof", e.nis_dof},
                                            {"nis_mean", e.nis_mean},
                                            {"nis_bounds", {e.nis_bound_lo, e.nis_bound_hi}},
                                            {"mass_excited_ticks", e.mass_excited_ticks},
                                            {"prediction_error_rms", vec_json(e.prediction_error_rms)}};
  } else {
    j["estimator"] = nullptr;
  }
  j["wall_time_s"] = r.wall_time_s;
  return j;
}

void nis_bounds(std::int64_t samples, int dof, double& lo, double& hi) {
  lo = 0.0;
  hi = 0.0;
  if (samples <= 0 || dof <= 0) return;
  const double k = static_cast<double>(samples) * dof;  // the sum is chi-square with k dof
  const double z = 1.959963984540054;                    // standard normal 97.5 % quantile
  const double a = 2.0 / (9.0 * k);
  auto quantile = [&](double zp) {
    const double c = 1.0 - a + zp * std::sqrt(a);
    return k * c * c * c;
  };
  lo = quantile(-z) / static_cast<double>(samples);
  hi = quantile(z) / static_cast<double>(samples);
}

}  // namespace rocket::sim
