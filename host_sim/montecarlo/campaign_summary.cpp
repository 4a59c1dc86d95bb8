#include "host_sim/montecarlo/campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "host_sim/sim/report.hpp"

namespace rocket::sim::mc {
namespace {

nlohmann::ordered_json stats(const std::vector<double>& v) {
  const SampleStats s = compute_stats(v);
  return {{"count", s.count}, {"median", s.median}, {"p99", s.p99}, {"max", s.max}};
}

// Adds a row's `name:count;...` statuses into totals.
void add_status_counts(const std::string& statuses, std::map<std::string, std::int64_t>& totals) {
  std::size_t begin = 0;
  while (begin < statuses.size()) {
    std::size_t end = statuses.find(';', begin);
    if (end == std::string::npos) end = statuses.size();
    const std::string item = statuses.substr(begin, end - begin);
    const std::size_t colon = item.rfind(':');
    char* rest = nullptr;
    const long long count = colon == std::string::npos ? 0 : std::strtoll(item.c_str() + colon + 1, &rest, 10);
    if (colon != std::string::npos && rest != nullptr && *rest == '\0') totals[item.substr(0, colon)] += count;
    begin = end + 1;
  }
}

}  // namespace

nlohmann::ordered_json identity_to_json(const CampaignIdentity& id) {
  return {{"campaign", id.campaign}, {"campaign_source", id.campaign_source}, {"campaign_hash", id.campaign_hash},
          {"fingerprint", id.fingerprint}, {"seed", id.seed}, {"runs", id.runs}, {"controller", id.controller},
          {"plant", id.plant}};
}

CampaignIdentity identity_from_json(const nlohmann::json& j) {
  CampaignIdentity id;
  try {
    id.campaign = j.at("campaign").get<std::string>();
    id.campaign_source = j.at("campaign_source").get<std::string>();
    id.campaign_hash = j.at("campaign_hash").get<std::string>();
    id.fingerprint = j.at("fingerprint").get<std::string>();
    id.seed = j.at("seed").get<std::uint64_t>();
    id.runs = j.at("runs").get<std::int64_t>();
    id.controller = j.at("controller").get<std::string>();
    id.plant = j.at("plant").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("shard.json: ") + e.what());
  }
  return id;
}

nlohmann::ordered_json campaign_summary(const CampaignIdentity& id, const std::vector<RunRow>& rows) {
  std::map<std::string, std::int64_t> outcomes = {{"landed", 0}, {"hard_landing", 0}, {"timeout", 0}, {"diverged", 0}};
  std::int64_t nonfinite = 0, bounds = 0, clamps = 0, ticks = 0;
  std::vector<double> ax, avx, avy, aal, aar, td_t, impulse_landed, fuel_landed, nis_means, mass_errors;
  std::int64_t nis_in_bounds = 0;  // runs whose mean NIS lies inside its 95 % interval
  int nis_dof = 0;
  std::map<std::string, std::int64_t> status_ticks;  // controller status -> ticks, over every run
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (const RunRow& r : rows) {
    ++outcomes[r.outcome];
    nonfinite += r.nonfinite_commands;
    bounds += r.command_bounds_violated;
    clamps += r.plant_clamps;
    ticks += r.ticks;
    add_status_counts(r.statuses, status_ticks);
    if (r.nis_mean && r.nis_samples > 0) {
      nis_means.push_back(*r.nis_mean);
      nis_dof = r.nis_dof;
      double lo = 0.0, hi = 0.0;
      nis_bounds(r.nis_samples, r.nis_dof, lo, hi);
      nis_in_bounds += (*r.nis_mean >= lo && *r.nis_mean <= hi) ? 1 : 0;
    }
    if (r.mass_error) mass_errors.push_back(std::abs(*r.mass_error));
    if (r.touchdown) {
      ax.push_back(std::abs(r.touchdown->x_err));
      avx.push_back(std::abs(r.touchdown->vx));
      avy.push_back(std::abs(r.touchdown->vy));
      aal.push_back(std::abs(r.touchdown->alpha));
      aar.push_back(std::abs(r.touchdown->alpha_rate));
      td_t.push_back(r.touchdown->t);
    }
    if (r.outcome == "landed") {
      impulse_landed.push_back(r.fuel_impulse);
      if (r.fuel_used) fuel_landed.push_back(*r.fuel_used);
    } else {
      failures.push_back({{"run", r.run}, {"seed", r.seed}, {"outcome", r.outcome}, {"failed_checks", r.failed_checks},
                          {"cause", r.detail}});
    }
  }
  const auto n = static_cast<std::int64_t>(rows.size());
  const std::int64_t landed = outcomes["landed"];
  const auto p99 = [](const std::vector<double>& v) { return compute_stats(v).p99; };
  const auto mx = [](const std::vector<double>& v) { return compute_stats(v).max; };
  nlohmann::ordered_json j = identity_to_json(id);
  j.erase("fingerprint");  // the summary describes the flights, not the binary (in shard.json)
  j["runs"] = n;
  j["landed"] = landed;
  j["success_rate"] = n > 0 ? static_cast<double>(landed) / static_cast<double>(n) : 0.0;
  j["outcomes"] = outcomes;
  j["nonfinite_commands"] = nonfinite;
  j["command_bounds_violated"] = bounds;
  j["plant_clamps"] = clamps;
  j["ticks"] = ticks;
  j["touchdowns"] = static_cast<std::int64_t>(ax.size());
  j["touchdown_abs_p99"] = {{"x_err", p99(ax)}, {"vx", p99(avx)}, {"vy", p99(avy)}, {"alpha", p99(aal)},
                            {"alpha_rate", p99(aar)}};
  j["touchdown_abs_max"] = {{"x_err", mx(ax)}, {"vx", mx(avx)}, {"vy", mx(avy)}, {"alpha", mx(aal)},
                            {"alpha_rate", mx(aar)}};
  j["touchdown_t"] = stats(td_t);
  j["fuel_impulse_landed"] = stats(impulse_landed);
  j["fuel_used_landed"] = stats(fuel_landed);
  j["status_ticks"] = status_ticks;
  if (!nis_means.empty()) {
    j["estimator"] = {{"runs", static_cast<std::int64_t>(nis_means.size())}, {"nis_dof", nis_dof},
                      {"nis_mean", stats(nis_means)}, {"runs_nis_in_bounds", nis_in_bounds},
                      {"mass_error_abs", stats(mass_errors)}};
  } else {
    j["estimator"] = nullptr;
  }
  j["failures"] = failures;
  return j;
}

}  // namespace rocket::sim::mc
