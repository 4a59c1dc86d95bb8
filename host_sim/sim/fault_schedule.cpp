#include "host_sim/sim/fault_schedule.hpp"

#include <cmath>
#include <limits>

namespace rocket::sim {

bool no_faults(const FaultsConfig& f) {
  for (const Vec2* w : {&f.measurement_nan, &f.measurement_inf, &f.measurement_frozen, &f.measurement_missing,
                        &f.measurement_outlier, &f.qp_failure, &f.qp_iteration_cap, &f.qp_nonfinite, &f.overrun}) {
    if ((*w)(1) > (*w)(0)) {
      return false;
    }
  }
  return f.clock_jump == 0.0;
}

std::optional<Vec6> MeasurementFaults::apply(double t, const Vec6& measured) {
  if (in_window(f_.measurement_missing, t)) {
    return std::nullopt;
  }
  Vec6 m = measured;
  if (in_window(f_.measurement_frozen, t)) {
    if (!frozen_) {
      frozen_ = measured;
    }
    m = *frozen_;
  } else {
    frozen_.reset();
  }
  if (in_window(f_.measurement_outlier, t)) {
    m += f_.outlier_offset;
  }
  if (in_window(f_.measurement_nan, t)) {
    m(f_.component) = std::numeric_limits<double>::quiet_NaN();
  }
  if (in_window(f_.measurement_inf, t)) {
    m(f_.component) = std::numeric_limits<double>::infinity();
  }
  return m;
}

QpFault qp_fault_at(const FaultsConfig& f, double t) {
  if (in_window(f.qp_nonfinite, t)) {
    return QpFault::NonFiniteData;
  }
  if (in_window(f.qp_failure, t)) {
    return QpFault::Failure;
  }
  if (in_window(f.qp_iteration_cap, t)) {
    return QpFault::IterationCap;
  }
  return QpFault::None;
}

void FaultClock::begin_tick(double t) {
  pending_ns_ = 0;
  if (in_window(f_.overrun, t)) {
    pending_ns_ += static_cast<std::int64_t>(std::llround(f_.overrun_delay * 1e9));
  }
  if (!jumped_ && f_.clock_jump != 0.0 && t + 1e-9 >= f_.clock_jump_time) {  // as in_window
    jumped_ = true;
    pending_ns_ += static_cast<std::int64_t>(std::llround(f_.clock_jump * 1e9));
  }
  first_reading_ = true;
}

std::uint64_t FaultClock::read(std::uint64_t base_ns) {
  const std::uint64_t r = base_ns + static_cast<std::uint64_t>(offset_ns_);  // modulo 2^64, as a clock wraps
  if (first_reading_) {
    first_reading_ = false;
    offset_ns_ += pending_ns_;
    pending_ns_ = 0;
  }
  return r;
}

}  // namespace rocket::sim
