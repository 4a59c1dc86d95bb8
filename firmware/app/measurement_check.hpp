#pragma once
// Plausibility check of a state measurement before it may reach the solver.

#include <cmath>
#include <cstdint>

#include "firmware/app/controller_settings.hpp"
#include "firmware/generated/rocket_dims.hpp"
#include "firmware/model/model_types.hpp"

namespace rocket::app {

enum class MeasurementStatus : std::uint8_t {
  Valid,
  NonFinite,     // NaN or Inf in a component
  OutOfRange,    // beyond the plausibility limits of ControllerSettings
  Inconsistent,  // plausible, but beyond the innovation gate around the model's prediction (an outlier)
  Frozen,        // bit for bit the previous accepted measurement (a stuck sensor: a flying vehicle never repeats)
  Missing,       // no measurement arrived this tick
};

constexpr const char* to_string(MeasurementStatus s) {
  switch (s) {
    case MeasurementStatus::Valid: return "valid";
    case MeasurementStatus::NonFinite: return "non_finite";
    case MeasurementStatus::OutOfRange: return "out_of_range";
    case MeasurementStatus::Inconsistent: return "inconsistent";
    case MeasurementStatus::Frozen: return "frozen";
    case MeasurementStatus::Missing: return "missing";
  }
  return "unknown";
}

// Checks the first `rows` state components (the rows of the measurement model; the others are not read).
template <typename T>
MeasurementStatus check_measurement(const model::State<T>& s, const ControllerSettings<T>& c, int rows = model::kNx) {
  using std::fabs;
  const T limit[model::kNx] = {c.max_abs_position, c.max_abs_position, c.max_abs_attitude,
                               c.max_abs_velocity, c.max_abs_velocity, c.max_abs_rate};
  for (int i = 0; i < rows; ++i) {
    if (!std::isfinite(s[i])) return MeasurementStatus::NonFinite;
  }
  for (int i = 0; i < rows; ++i) {
    if (!(fabs(s[i]) <= limit[i])) return MeasurementStatus::OutOfRange;
  }
  return MeasurementStatus::Valid;
}

}  // namespace rocket::app
