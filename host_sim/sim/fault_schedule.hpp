// The faults of a scenario's [faults] section (docs/faults.md), turned into what each tick sees: the
// measurement the simulator hands the controller, the fault of each QP solve, the controller's clock.
// Pure functions of the scenario and the tick time [s], so a run with faults replays exactly.
#pragma once

#include <cstdint>
#include <optional>

#include "firmware/common/fault_hook.hpp"
#include "host_sim/common/types.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

// Tick time t [s] is inside window w = [t_begin, t_end), to 1 ns (tick times are k * period, not exact).
inline bool in_window(const Vec2& w, double t) { return t + 1e-9 >= w(0) && t + 1e-9 < w(1); }

// True when the section injects nothing.
bool no_faults(const FaultsConfig& f);

// Measurement faults, in the simulator (between the sensor model and the controller).
class MeasurementFaults {
 public:
  explicit MeasurementFaults(const FaultsConfig& faults) : f_(faults) {}
  // What the controller receives at tick t for the measured state: empty when the measurement is missing.
  std::optional<Vec6> apply(double t, const Vec6& measured);

 private:
  FaultsConfig f_;
  std::optional<Vec6> frozen_;  // the value a frozen sensor repeats
};

// Fault of every QP solve during the tick at t (the firmware controller's fault hook).
QpFault qp_fault_at(const FaultsConfig& f, double t);

// The controller's clock under the overrun and clock-jump faults: a base clock [ns] plus an offset that
// grows after the first reading of an affected tick (so the tick itself reads as late, or jumped).
class FaultClock {
 public:
  explicit FaultClock(const FaultsConfig& faults) : f_(faults) {}
  // Called before the controller's tick at t [s].
  void begin_tick(double t);
  // The reading [ns] for base reading `base_ns`.
  std::uint64_t read(std::uint64_t base_ns);

 private:
  FaultsConfig f_;
  std::int64_t offset_ns_ = 0;
  std::int64_t pending_ns_ = 0;  // added after the tick's first reading
  bool first_reading_ = false;
  bool jumped_ = false;
};

}  // namespace rocket::sim
