// Outcome of a closed-loop landing (docs/cli.md): landed, hard_landing, timeout, diverged.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/plant/plant.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

enum class Outcome : std::uint8_t {
  kLanded,       // touchdown inside every tolerance of [touchdown], by touchdown.t_max
  kHardLanding,  // touchdown outside a state tolerance
  kTimeout,      // no touchdown within simulation.t_max, or a touchdown within tolerances after touchdown.t_max
  kDiverged,     // state non-finite or beyond the [simulation] divergence limits
};

const char* to_string(Outcome outcome);

struct OutcomeDecision {
  Outcome outcome = Outcome::kTimeout;
  std::vector<std::string> failed_checks;  // keys of [touchdown] that failed: x_err, vx, vy, alpha, alpha_rate,
                                           // upright (upright_time), t_max
  std::string detail;                      // one line, e.g. "|vx| = 0.31 m/s > 0.1"
};

// Tolerance checks of a touchdown state against scenario.touchdown (|x - target.x|, |vx|, |vy|, |alpha|,
// |alpha_rate|, upright after contact when the plant says, t <= t_max); returns the failed keys in that order with their one-line descriptions.
std::vector<std::pair<std::string, std::string>> failed_touchdown_checks(const TouchdownEvent& touchdown,
                                                                         const Scenario& scenario);

// Classifies a finished run: touchdown (if any) first, else diverged, else timeout.
OutcomeDecision classify_outcome(const std::optional<TouchdownEvent>& touchdown, bool diverged,
                                 const std::string& divergence_reason, const Scenario& scenario);

// Why state s is diverged under scenario.simulation limits (empty string when it is not).
std::string divergence_reason(const Vec6& s, const Scenario& scenario);

}  // namespace rocket::sim
