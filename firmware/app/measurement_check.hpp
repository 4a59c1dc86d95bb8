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

template <typename T>
MeasurementStatus check_measurement(const model::State<T>& s, const ControllerSettings<T>& c) {
  using std::fabs;
  if (!s.allFinite()) return MeasurementStatus::NonFinite;
  const bool in_range = fabs(s[gen::kX]) <= c.max_abs_position && fabs(s[gen::kY]) <= c.max_abs_position &&
                        fabs(s[gen::kAlpha]) <= c.max_abs_attitude && fabs(s[gen::kVx]) <= c.max_abs_velocity &&
                        fabs(s[gen::kVy]) <= c.max_abs_velocity && fabs(s[gen::kAlphaRate]) <= c.max_abs_rate;
  return in_range ? MeasurementStatus::Valid : MeasurementStatus::OutOfRange;
}

}  // namespace rocket::app
