#include "host_sim/sim/outcome.hpp"

#include <cmath>
#include <utility>

#include "host_sim/common/format.hpp"

namespace rocket::sim {

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kLanded: return "landed";
    case Outcome::kHardLanding: return "hard_landing";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kDiverged: return "diverged";
  }
  return "unknown";
}

std::vector<std::pair<std::string, std::string>> failed_touchdown_checks(const TouchdownEvent& touchdown,
                                                                         const Scenario& scenario) {
  const TouchdownConfig& tol = scenario.touchdown;
  const Vec6& s = touchdown.state;
  std::vector<std::pair<std::string, std::string>> failed;
  auto check = [&failed](const char* key, const char* shown, double value, double limit, const char* unit) {
    if (!(std::abs(value) <= limit)) {
      failed.emplace_back(
          key, std::string(shown) + " = " + format_short(std::abs(value)) + " " + unit + " > " + format_short(limit));
    }
  };
  check("x_err", "|x - target.x|", s(gen::kX) - scenario.target.x, tol.x_err, "m");
  check("vx", "|vx|", s(gen::kVx), tol.vx, "m/s");
  check("vy", "|vy|", s(gen::kVy), tol.vy, "m/s");
  check("alpha", "|alpha|", s(gen::kAlpha), tol.alpha, "rad");
  check("alpha_rate", "|alpha_rate|", s(gen::kAlphaRate), tol.alpha_rate, "rad/s");
  if (touchdown.upright.has_value() && !*touchdown.upright) {
    failed.emplace_back("upright", "tipped over within upright_time " + format_short(tol.upright_time) +
                                       " s of contact (max |alpha| " + format_short(touchdown.max_tilt_after) +
                                       " rad)");
  }
  if (!(touchdown.t <= tol.t_max)) {
    failed.emplace_back("t_max",
                        "touchdown at t = " + format_short(touchdown.t) + " s > t_max " + format_short(tol.t_max));
  }
  return failed;
}

OutcomeDecision classify_outcome(const std::optional<TouchdownEvent>& touchdown, bool diverged,
                                 const std::string& divergence_reason_text, const Scenario& scenario) {
  OutcomeDecision d;
  if (touchdown) {
    const auto failed = failed_touchdown_checks(*touchdown, scenario);
    bool state_failed = false;
    for (const auto& [key, text] : failed) {
      d.failed_checks.push_back(key);
      d.detail += (d.detail.empty() ? "" : "; ") + text;
      state_failed = state_failed || key != "t_max";
    }
    if (failed.empty()) {
      d.outcome = Outcome::kLanded;
      d.detail = "touchdown inside all tolerances";
    } else {
      d.outcome = state_failed ? Outcome::kHardLanding : Outcome::kTimeout;
    }
    return d;
  }
  if (diverged) {
    d.outcome = Outcome::kDiverged;
    d.detail = divergence_reason_text;
    return d;
  }
  d.outcome = Outcome::kTimeout;
  d.detail = "no touchdown by simulation.t_max = " + format_short(scenario.simulation.t_max) + " s";
  return d;
}

std::string divergence_reason(const Vec6& s, const Scenario& scenario) {
  const SimulationConfig& lim = scenario.simulation;
  if (!s.allFinite()) {
    return "non-finite state";
  }
  if (std::abs(s(gen::kX) - scenario.target.x) > lim.max_distance) {
    return "|x - target.x| = " + format_short(std::abs(s(gen::kX) - scenario.target.x)) +
           " m > simulation.max_distance";
  }
  if (std::abs(s(gen::kY)) > lim.max_distance) {
    return "|y| = " + format_short(std::abs(s(gen::kY))) + " m > simulation.max_distance";
  }
  if (std::abs(s(gen::kVx)) > lim.max_speed || std::abs(s(gen::kVy)) > lim.max_speed) {
    return "speed component above simulation.max_speed";
  }
  if (std::abs(s(gen::kAlphaRate)) > lim.max_alpha_rate) {
    return "|alpha_rate| = " + format_short(std::abs(s(gen::kAlphaRate))) + " rad/s > simulation.max_alpha_rate";
  }
  return "";
}

}  // namespace rocket::sim
