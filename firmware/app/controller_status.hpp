#pragma once
// What the flight controller did on one tick.

#include <cstdint>

namespace rocket::app {

enum class ControllerStatus : std::uint8_t {
  Optimal,             // command from this tick's solve
  SuboptimalSolve,     // this tick's solve hit an iteration cap or the budget; its plan was used
  PreviousPlan,        // the solve failed: command from the previous plan, shifted to now
  SafeLaw,             // repeated failures: attitude hold + hover thrust; the solver is re-initialized
  InvalidMeasurement,  // non-finite or implausible measurement: not solved; previous plan or safe law flown
};

constexpr const char* to_string(ControllerStatus s) {
  switch (s) {
    case ControllerStatus::Optimal: return "solved";
    case ControllerStatus::SuboptimalSolve: return "suboptimal";
    case ControllerStatus::PreviousPlan: return "previous_plan";
    case ControllerStatus::SafeLaw: return "safe_law";
    case ControllerStatus::InvalidMeasurement: return "invalid_measurement";
  }
  return "unknown";
}

}  // namespace rocket::app
