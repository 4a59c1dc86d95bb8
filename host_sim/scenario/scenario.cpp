#include "host_sim/scenario/scenario.hpp"

#include <cmath>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "firmware/generated/rocket_dims.hpp"
#include "host_sim/common/format.hpp"
#include "host_sim/scenario/compiled_dims.hpp"
#include "host_sim/scenario/scenario_error.hpp"
#include "host_sim/scenario/scenario_schema.hpp"

namespace rocket::sim {

bool Bounds::contains(double v) const {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Bounds::describe() const {
  if (text != nullptr) {
    return text;
  }
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && !has_hi) {
    return std::string(lo_open ? "> " : ">= ") + format_double(lo);
  }
  if (!has_lo && has_hi) {
    return std::string(hi_open ? "< " : "<= ") + format_double(hi);
  }
  if (!has_lo && !has_hi) {
    return "finite";
  }
  return std::string("in ") + (lo_open ? "(" : "[") + format_double(lo) + ", " + format_double(hi) +
         (hi_open ? ")" : "]");
}

Bounds any_value() { return Bounds{}; }
Bounds greater(double lo) { return Bounds{lo, Bounds{}.hi, true, false, nullptr}; }
Bounds at_least(double lo) { return Bounds{lo, Bounds{}.hi, false, false, nullptr}; }
Bounds interval(double lo, bool lo_open, double hi, bool hi_open, const char* text) {
  return Bounds{lo, hi, lo_open, hi_open, text};
}

namespace {

[[noreturn]] void fail(ScenarioErrorKind kind, const std::string& key, const std::string& detail) {
  throw ScenarioError(kind, "", key, 0, 0, detail);
}

// key: full key of the value, with an element index for arrays ("initial.state[2]").
void check_number(const std::string& key, double v, const Bounds& b) {
  if (!std::isfinite(v)) {
    fail(ScenarioErrorKind::NonFinite, key, key + " must be finite (got " + format_double(v) + ")");
  }
  if (!b.contains(v)) {
    fail(ScenarioErrorKind::OutOfRange, key, key + " must be " + b.describe() + " (got " + format_double(v) + ")");
  }
}

template <class M>
void check_member(const std::string& key, const M& member, const Bounds& b) {
  if constexpr (std::is_same_v<M, bool>) {
    static_cast<void>(key);
    static_cast<void>(member);
    static_cast<void>(b);
  } else if constexpr (std::is_floating_point_v<M> || std::is_integral_v<M>) {
    check_number(key, static_cast<double>(member), b);
  } else {
    for (Eigen::Index i = 0; i < member.size(); ++i) {
      check_number(key + "[" + std::to_string(i) + "]", member(i), b);
    }
  }
}

void check_vehicle_limits(const std::string& section, const VehicleConfig& v) {
  if (!(v.thrust_max > v.thrust_min)) {
    fail(ScenarioErrorKind::OutOfRange, section + ".thrust_max",
         section + ".thrust_max must be > " + section + ".thrust_min (got " + format_double(v.thrust_max) +
             " <= " + format_double(v.thrust_min) + ")");
  }
}

// Fuel burn needs both keys: a specific impulse and a dry mass below the wet mass.
void check_fuel(const PlantConfig& p) {
  const bool isp = p.isp > 0.0;
  const bool dry = p.dry_mass > 0.0;
  if (isp && !dry) {
    fail(ScenarioErrorKind::OutOfRange, "plant.dry_mass",
         "plant.dry_mass must be given (> 0) with plant.isp (" + format_double(p.isp) + " s)");
  }
  if (dry && !isp) {
    fail(ScenarioErrorKind::OutOfRange, "plant.isp",
         "plant.isp must be given (> 0) with plant.dry_mass (" + format_double(p.dry_mass) + " kg)");
  }
  if (dry && !(p.dry_mass < p.mass)) {
    fail(ScenarioErrorKind::OutOfRange, "plant.dry_mass",
         "plant.dry_mass (" + format_double(p.dry_mass) + " kg) must be below plant.mass (" + format_double(p.mass) +
             " kg): the plant would carry no propellant");
  }
}

// Wind only acts through a drag area: wind keys without one would silently do nothing.
void check_wind_needs_drag(const DisturbanceConfig& d) {
  if (d.drag_area_axial > 0.0 || d.drag_area_normal > 0.0) return;
  const char* key = !d.wind_speed.isZero(0.0)   ? "disturbance.wind_speed"
                    : !d.gust_speed.isZero(0.0) ? "disturbance.gust_speed"
                    : d.turbulence_std > 0.0    ? "disturbance.turbulence_std"
                                                : nullptr;
  if (key != nullptr) {
    fail(ScenarioErrorKind::OutOfRange, key,
         std::string(key) + " has no effect without disturbance.drag_area_normal or disturbance.drag_area_axial");
  }
}

// Every fault window runs forwards.
void check_fault_windows(const FaultsConfig& f) {
  visit_fields(f, [](const char* key, const auto& member, const Bounds&) {
    if constexpr (std::is_same_v<std::decay_t<decltype(member)>, Vec2>) {
      if (!(member(1) >= member(0))) {
        fail(ScenarioErrorKind::OutOfRange, std::string("faults.") + key,
             std::string("faults.") + key + " must be a window [t_begin, t_end] with t_begin <= t_end (got [" +
                 format_double(member(0)) + ", " + format_double(member(1)) + "])");
      }
    }
  });
}

// The controller's vehicle must be able to hover: thrust_max above its weight. (A heavier [plant] is a
// legitimate dispersion and stays allowed.)
void check_can_lift(const VehicleConfig& v) {
  const double weight = v.mass * v.gravity;  // [N]
  if (!(v.thrust_max > weight)) {
    fail(ScenarioErrorKind::OutOfRange, "vehicle.thrust_max",
         "vehicle.thrust_max (" + format_double(v.thrust_max) + " N) cannot lift vehicle.mass (" +
             format_double(v.mass) + " kg, weight " + format_short(weight) + " N)");
  }
}

// The initial state must be physically possible and inside the simulation's divergence limits: the lowest
// point of the body (the truth's geometry, model::lowest_point_height) at or above the ground.
void check_initial_state(const Scenario& s) {
  const Vec6& x = s.initial.state;
  const double lowest = model::lowest_point_height(x, s.plant);  // [m]
  if (lowest < 0.0) {
    fail(ScenarioErrorKind::OutOfRange, "initial.state",
         "initial.state puts the body below the ground (lowest point at " + format_short(lowest) +
             " m for y = " + format_double(x(gen::kY)) + ", alpha = " + format_double(x(gen::kAlpha)) + ")");
  }
  const SimulationConfig& sim = s.simulation;
  if (std::abs(x(gen::kX) - s.target.x) > sim.max_distance || std::abs(x(gen::kY)) > sim.max_distance) {
    fail(ScenarioErrorKind::OutOfRange, "initial.state",
         "initial.state is beyond simulation.max_distance (" + format_double(sim.max_distance) + " m) from the pad");
  }
  if (std::abs(x(gen::kVx)) > sim.max_speed || std::abs(x(gen::kVy)) > sim.max_speed) {
    fail(ScenarioErrorKind::OutOfRange, "initial.state",
         "initial.state speed is beyond simulation.max_speed (" + format_double(sim.max_speed) + " m/s)");
  }
  if (std::abs(x(gen::kAlphaRate)) > sim.max_alpha_rate) {
    fail(ScenarioErrorKind::OutOfRange, "initial.state[5]",
         "initial.state[5] is beyond simulation.max_alpha_rate (" + format_double(sim.max_alpha_rate) + " rad/s)");
  }
}

void check_alpha_bound(const std::string& section, const FormulationConfig& f) {
  if (f.alpha_bound_enabled && !(f.alpha_max > 0.0)) {
    fail(ScenarioErrorKind::OutOfRange, section + ".alpha_max",
         section + ".alpha_max must be > 0 when " + section + ".alpha_bound_enabled is true (got " +
             format_double(f.alpha_max) + ")");
  }
}

void check_thrust_floor(const std::string& section, const FormulationConfig& f, const VehicleConfig& v) {
  if (!(f.thrust_floor < v.thrust_max)) {
    fail(ScenarioErrorKind::OutOfRange, section + ".thrust_floor",
         section + ".thrust_floor must be < vehicle.thrust_max (got " + format_double(f.thrust_floor) +
             " >= " + format_double(v.thrust_max) + ")");
  }
}

// Only the last `rate_states` inputs have a previous-input state: a rate weight on another is an error.
void check_rate_weights(const std::string& section, const FormulationConfig& f, int rate_states) {
  for (int i = 0; i < kInputSize - rate_states; ++i) {
    if (f.input_rate_weight(i) != 0.0) {
      fail(ScenarioErrorKind::OutOfRange, section + ".input_rate_weight",
           section + ".input_rate_weight[" + std::to_string(i) + "] must be 0: this formulation has input-rate " +
               "states for its last " + std::to_string(rate_states) + " of " + std::to_string(kInputSize) +
               " inputs (got " + format_double(f.input_rate_weight(i)) + ")");
    }
  }
}

// The lateral-speed rows exist in a formulation compiled with 5 general rows, the braking chords (pieces of the
// descent-rate row) with 3 or more (mpc/ocp_dims.hpp).
void check_lateral_rows(const std::string& section, const FormulationConfig& f, int rows) {
  if (f.lateral_speed_gain > 0.0 && rows < 5) {
    fail(ScenarioErrorKind::OutOfRange, section + ".lateral_speed_gain",
         section + ".lateral_speed_gain must be 0: this formulation is compiled with " + std::to_string(rows) +
             " general rows, without the lateral-speed rows (got " + format_double(f.lateral_speed_gain) + ")");
  }
  if (f.braking_gain > 0.0 && rows < 3) {
    fail(ScenarioErrorKind::OutOfRange, section + ".braking_gain",
         section + ".braking_gain must be 0: this formulation is compiled with " + std::to_string(rows) +
             " general rows, without the descent-rate row (got " + format_double(f.braking_gain) + ")");
  }
  if (f.braking_upper_gain > 0.0 && rows < 3) {
    fail(ScenarioErrorKind::OutOfRange, section + ".braking_upper_gain",
         section + ".braking_upper_gain must be 0: this formulation is compiled with " + std::to_string(rows) +
             " general rows, without the descent-rate row (got " + format_double(f.braking_upper_gain) + ")");
  }
}

void check_compiled(const std::string& key, int value, int compiled, const char* what) {
  if (value != compiled) {
    fail(ScenarioErrorKind::CompileTimeMismatch, key,
         key + " must equal the compiled " + what + " " + std::to_string(compiled) + " (got " + std::to_string(value) +
             "); it is a compile-time size: " + kRegenerateHint);
  }
}

// Flattened view used for equality: (key, numbers) and (key, text) in schema order.
using FlatValue = std::variant<std::vector<double>, std::string>;

std::vector<std::pair<std::string, FlatValue>> flatten(const Scenario& s) {
  std::vector<std::pair<std::string, FlatValue>> out;
  out.emplace_back("name", FlatValue(s.name));
  visit_sections(s, [&](const char* section, const auto& cfg) {
    visit_fields(cfg, [&](const char* key, const auto& member, const Bounds&) {
      using M = std::decay_t<decltype(member)>;
      std::vector<double> values;
      if constexpr (std::is_same_v<M, bool>) {
        values.push_back(member ? 1.0 : 0.0);
      } else if constexpr (std::is_floating_point_v<M> || std::is_integral_v<M>) {
        values.push_back(static_cast<double>(member));
      } else {
        for (Eigen::Index i = 0; i < member.size(); ++i) {
          values.push_back(member(i));
        }
      }
      out.emplace_back(std::string(section) + "." + key, FlatValue(std::move(values)));
    });
  });
  return out;
}

}  // namespace

void validate(const Scenario& s) {
  if (s.name.empty()) {
    fail(ScenarioErrorKind::OutOfRange, "name", "name must not be empty");
  }
  visit_sections(s, [](const char* section, const auto& cfg) {
    visit_fields(cfg, [section](const char* key, const auto& member, const Bounds& b) {
      check_member(std::string(section) + "." + key, member, b);
    });
  });
  check_vehicle_limits("vehicle", s.vehicle);
  check_vehicle_limits("plant", s.plant);
  check_fuel(s.plant);
  check_fault_windows(s.faults);
  check_wind_needs_drag(s.disturbance);
  check_can_lift(s.vehicle);
  check_initial_state(s);
  check_alpha_bound("formulation.paper", s.formulation.paper);
  check_alpha_bound("formulation.landing", s.formulation.landing);
  check_thrust_floor("formulation.paper", s.formulation.paper, s.vehicle);
  check_thrust_floor("formulation.landing", s.formulation.landing, s.vehicle);
  check_rate_weights("formulation.paper", s.formulation.paper, kCompiledPaperRateStates);
  check_rate_weights("formulation.landing", s.formulation.landing, kCompiledLandingRateStates);
  check_lateral_rows("formulation.paper", s.formulation.paper, kCompiledPaperRows);
  check_lateral_rows("formulation.landing", s.formulation.landing, kCompiledLandingRows);
  check_compiled("formulation.paper.horizon", s.formulation.paper.horizon, kCompiledPaperHorizon, "horizon");
  check_compiled("formulation.paper.substeps", s.formulation.paper.substeps, kCompiledPaperSubsteps, "substeps");
  check_compiled("formulation.landing.horizon", s.formulation.landing.horizon, kCompiledLandingHorizon, "horizon");
  check_compiled("formulation.landing.substeps", s.formulation.landing.substeps, kCompiledLandingSubsteps, "substeps");
}

bool operator==(const Scenario& a, const Scenario& b) { return flatten(a) == flatten(b); }
bool operator!=(const Scenario& a, const Scenario& b) { return !(a == b); }

Vec6 target_state(const Scenario& s) {
  Vec6 t = Vec6::Zero();
  t(0) = s.target.x;
  return t;
}

}  // namespace rocket::sim
