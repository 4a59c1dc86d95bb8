#include "host_sim/montecarlo/campaign.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "host_sim/montecarlo/sampler.hpp"
#include "host_sim/scenario/landing_envelope.hpp"
#include "host_sim/scenario/scenario_error.hpp"
#include "host_sim/scenario/scenario_table.hpp"

namespace rocket::sim::mc {
namespace {

// The built-in campaigns, composed around the contract's envelopes (host_sim/scenario/landing_envelope.hpp).
std::string touchdown_by(double t) { return "touchdown.t_max = " + toml_float(t) + "\n"; }

// The dispersed flights of docs/robustness.md: the contract's landing envelope, touchdown by 40 s within the
// dispersed tolerances (|x - pad| <= 1 m, |vx| <= 0.2 m/s, |vy| <= 1 m/s, |alpha| <= 0.05 rad, |alpha_rate| <=
// 0.1 rad/s), the flight configuration's navigation filter.
constexpr const char* kDispersedBase =
    "[scenario]\n"
    "touchdown.t_max = 40.0\n"
    "touchdown.x_err = 1.0\n"
    "touchdown.vx = 0.2\n"
    "touchdown.vy = 1.0\n"
    "touchdown.alpha = 0.05\n"
    "touchdown.alpha_rate = 0.1\n";
// Wind through the drag model: 0.1 m^2 across the body (12.8 m/s of side wind load it with 10 N, 20.2 m/s
// with 25 N), a little along it, the centre of pressure 0.5 m above the centre of mass.
constexpr const char* kDragBody =
    "disturbance.drag_area_normal = 0.1\n"
    "disturbance.drag_area_axial = 0.01\n"
    "disturbance.cp_offset = 0.5\n";
constexpr const char* kFuelBurn =
    "plant.isp = 200.0\n"
    "plant.dry_mass = 20.0\n"
    "estimator.isp = 200.0\n";
constexpr const char* kSensorNoise = "noise_std = [0.5, 0.5, 0.005, 0.05, 0.05, 0.005]\nnoise_scale = 1.0\n";
constexpr const char* kWind =
    "wind_speed_x = [-12.8, 12.8]\n"
    "gust_speed_x = [-7.4, 7.4]\n"
    "gust_start = [0.0, 20.0]\n"
    "gust_duration = [1.0, 5.0]\n";
constexpr const char* kFaultWindows =
    "faults.measurement_nan = [3.0, 3.3]\n"
    "faults.measurement_inf = [4.0, 4.1]\n"
    "faults.measurement_frozen = [5.0, 5.5]\n"
    "faults.measurement_missing = [7.0, 7.4]\n"
    "faults.measurement_outlier = [9.0, 9.2]\n"
    "faults.outlier_offset = [0.0, 40.0, 0.0, 0.0, 0.0, 0.0]\n"
    "faults.qp_failure = [11.0, 11.3]\n"
    "faults.qp_iteration_cap = [13.0, 13.5]\n"
    "faults.qp_nonfinite = [15.0, 15.06]\n"
    "faults.overrun = [17.0, 17.2]\n"
    "faults.overrun_delay = 0.05\n"
    "faults.clock_jump_time = 19.0\n"
    "faults.clock_jump = -2.0\n";

std::string header(const char* name, const char* description, int runs) {
  return std::string("name = \"") + name + "\"\ndescription = \"" + description + "\"\nruns = " + std::to_string(runs) +
         "\n";
}

std::map<std::string, std::string> make_builtins() {
  const std::string envelope = initial_table(kLandingEnvelope);
  const std::string by = touchdown_by(kEnvelopeTouchdownBy);
  std::map<std::string, std::string> t;
  t["nominal"] = header("nominal", "the landing envelope, true state, exact model", 1000) + "[scenario]\n" + by + envelope;
  t["stretch"] = header("stretch", "the stretch envelope: the landing envelope with y0 from 300 m", 1000) +
                 "[scenario]\n" + by + initial_table(kStretchEnvelope);
  t["noise"] = header("noise", "the landing envelope with the sensor noise of docs/robustness.md", 200) + kDispersedBase +
               envelope + "[dispersion]\n" + kSensorNoise;
  t["wind"] = header("wind", "the landing envelope in a side wind of up to 10 N plus gusts, 25 N at most", 200) +
              kDispersedBase + kDragBody + envelope + "[dispersion]\n" + kWind;
  t["mass"] = header("mass", "the landing envelope with the plant mass +-10 % and fuel burn", 200) + kDispersedBase +
              kFuelBurn + envelope + "[dispersion]\nplant_mass_scale = [0.9, 1.1]\n";
  t["dispersed"] = header("dispersed", "the landing envelope with all of noise, wind, mass, fuel burn and actuator errors",
                          200) +
                   kDispersedBase + kDragBody + kFuelBurn + envelope + "[dispersion]\n" + kSensorNoise + kWind +
                   "plant_mass_scale = [0.9, 1.1]\n"
                   "thrust_scale = [0.95, 1.05]\n"
                   "nozzle_bias = [-0.01, 0.01]\n"
                   "delay_ticks = [0, 2]\n";
  t["faults"] = header("faults", "the landing envelope through every fault class of [faults], one window each", 200) +
                "[scenario]\n" + by + kFaultWindows + envelope;
  return t;
}

const std::map<std::string, std::string>& builtins() {
  static const std::map<std::string, std::string> table = make_builtins();
  return table;
}

struct Position {
  int line = 0;
  int column = 0;
};

Position position_of(const toml::node& node) {
  const auto& src = node.source();
  return {static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)};
}

class CampaignReader {
 public:
  CampaignReader(const toml::table& root, std::string source) : root_(root), source_(std::move(source)) {}

  Campaign read(std::string text) {
    Campaign c;
    c.source = source_;
    c.text = std::move(text);
    check_keys(root_, "", {"name", "description", "runs", "scenario", "initial", "dispersion"});
    c.name = read_string("name", "");
    if (c.name.empty()) {
      fail(root_, "name", ScenarioErrorKind::OutOfRange, "name must be a non-empty string");
    }
    c.description = read_string("description", "");
    c.runs = read_int(root_, "runs", 100, 1, 100000000);
    c.base = reference_scenario();
    if (const toml::node* sc = root_.get("scenario")) {
      if (!sc->is_table()) {
        fail(*sc, "scenario", ScenarioErrorKind::WrongType, "scenario must be a table of scenario-file keys");
      }
      c.base = parse_scenario_table(*sc->as_table(), source_, reference_scenario());
    }
    read_initial(c);
    read_dispersions(c);
    check_extremes(c);
    return c;
  }

 private:
  [[noreturn]] void fail(const toml::node& node, const std::string& key, ScenarioErrorKind kind,
                         const std::string& detail) const {
    const Position p = position_of(node);
    throw ScenarioError(kind, source_, key, p.line, p.column, detail);
  }

  void check_keys(const toml::table& table, const std::string& prefix, const std::vector<std::string>& allowed) {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      bool known = false;
      for (const std::string& a : allowed) {
        known = known || a == key;
      }
      if (!known) {
        std::string list;
        for (const std::string& a : allowed) {
          list += (list.empty() ? "" : ", ") + a;
        }
        const std::string full = prefix.empty() ? key : prefix + "." + key;
        fail(node, full, ScenarioErrorKind::UnknownKey,
             "unknown key '" + full + "' (expected one of: " + list + ")");
      }
    }
  }

  std::string read_string(const char* key, const std::string& fallback) {
    const toml::node* n = root_.get(key);
    if (n == nullptr) {
      return fallback;
    }
    if (!n->is_string()) {
      fail(*n, key, ScenarioErrorKind::WrongType, std::string(key) + " must be a string");
    }
    return n->as_string()->get();
  }

  std::int64_t read_int(const toml::table& t, const std::string& key, std::int64_t fallback, std::int64_t lo,
                        std::int64_t hi, const std::string& full = "") {
    const std::string name = full.empty() ? key : full;
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      return fallback;
    }
    if (!n->is_integer()) {
      fail(*n, name, ScenarioErrorKind::WrongType, name + " must be an integer");
    }
    const std::int64_t v = n->as_integer()->get();
    if (v < lo || v > hi) {
      fail(*n, name, ScenarioErrorKind::OutOfRange,
           name + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + std::to_string(v) +
               ")");
    }
    return v;
  }

  double number(const toml::node& n, const std::string& name) {
    if (!n.is_number()) {
      fail(n, name, ScenarioErrorKind::WrongType, name + " must be a number");
    }
    const double v = n.value<double>().value_or(0.0);
    if (!std::isfinite(v)) {
      fail(n, name, ScenarioErrorKind::NonFinite, name + " must be finite");
    }
    return v;
  }

  // A number (fixed) or [lo, hi] with lo <= hi, each inside `ok` (described by `range`).
  Range read_range(const toml::table& t, const std::string& section, const char* key, Range fallback,
                   const std::function<bool(double)>& ok, const char* range, bool integer = false) {
    const std::string name = section + "." + key;
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      return fallback;
    }
    Range r;
    if (const toml::array* a = n->as_array()) {
      if (a->size() != 2) {
        fail(*n, name, ScenarioErrorKind::WrongLength, name + " must be a number or [lo, hi]");
      }
      r.lo = element((*a)[0], name + "[0]", integer);
      r.hi = element((*a)[1], name + "[1]", integer);
      if (r.lo > r.hi) {
        fail(*n, name, ScenarioErrorKind::OutOfRange, name + ": lo must be <= hi");
      }
    } else {
      r.lo = r.hi = element(*n, name, integer);
    }
    if (!ok(r.lo) || !ok(r.hi)) {
      fail(*n, name, ScenarioErrorKind::OutOfRange, name + " must be " + range);
    }
    return r;
  }

  double element(const toml::node& n, const std::string& name, bool integer) {
    if (integer && !n.is_integer()) {
      fail(n, name, ScenarioErrorKind::WrongType, name + " must be an integer");
    }
    return number(n, name);
  }

  const toml::table* section(const char* name) {
    const toml::node* n = root_.get(name);
    if (n == nullptr) {
      return nullptr;
    }
    if (!n->is_table()) {
      fail(*n, name, ScenarioErrorKind::WrongType, std::string(name) + " must be a table");
    }
    return n->as_table();
  }

  void read_initial(Campaign& c) {
    static const char* const kKeys[kStateSize] = {"x", "y", "alpha", "vx", "vy", "alpha_rate"};
    for (int i = 0; i < kStateSize; ++i) {  // default: the base scenario's initial state, fixed
      c.initial.state[static_cast<std::size_t>(i)] = Range{c.base.initial.state(i), c.base.initial.state(i)};
    }
    const toml::table* t = section("initial");
    if (t == nullptr) {
      return;
    }
    check_keys(*t, "initial", {"x", "y", "alpha", "vx", "vy", "alpha_rate", "reference", "corners"});
    const auto finite = [](double) { return true; };
    for (int i = 0; i < kStateSize; ++i) {
      auto& r = c.initial.state[static_cast<std::size_t>(i)];
      r = read_range(*t, "initial", kKeys[i], r, finite, "finite");
    }
    c.initial.reference = read_bool(*t, "initial", "reference", true);
    c.initial.corners = read_bool(*t, "initial", "corners", true);
  }

  bool read_bool(const toml::table& t, const std::string& section, const char* key, bool fallback) {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      return fallback;
    }
    if (!n->is_boolean()) {
      fail(*n, section + "." + key, ScenarioErrorKind::WrongType, section + "." + key + " must be true or false");
    }
    return n->as_boolean()->get();
  }

  void read_dispersions(Campaign& c) {
    Dispersions& d = c.dispersion;
    const DisturbanceConfig& b = c.base.disturbance;  // the later dispersions default to the base's values
    const auto fixed = [](double v) { return Range{v, v}; };
    d.wind_speed_x = fixed(b.wind_speed(0));
    d.wind_speed_y = fixed(b.wind_speed(1));
    d.turbulence_std = fixed(b.turbulence_std);
    d.sensor_delay_ticks = fixed(static_cast<double>(b.sensor_delay_ticks));
    d.thrust_lag = fixed(b.thrust_lag);
    d.nozzle_lag = fixed(b.nozzle_lag);
    d.gust_speed_x = fixed(b.gust_speed(0));
    d.gust_speed_y = fixed(b.gust_speed(1));
    const toml::table* t = section("dispersion");
    if (t == nullptr) {
      return;
    }
    check_keys(*t, "dispersion",
               {"plant_mass_scale", "plant_length_scale", "thrust_scale", "thrust_bias", "nozzle_bias", "wind_x",
                "wind_y", "torque", "gust_x", "gust_y", "gust_start", "gust_duration", "noise_scale", "noise_std",
                "delay_ticks", "wind_speed_x", "wind_speed_y", "turbulence_std", "sensor_delay_ticks", "thrust_lag",
                "nozzle_lag", "gust_speed_x", "gust_speed_y"});
    const auto positive = [](double v) { return v > 0.0; };
    const auto non_negative = [](double v) { return v >= 0.0; };
    const auto any = [](double) { return true; };
    const auto nozzle = [](double v) { return std::abs(v) < 1.5707963267948966; };
    const auto delay = [](double v) { return v >= 0.0 && v <= 1000.0; };
    d.plant_mass_scale = read_range(*t, "dispersion", "plant_mass_scale", d.plant_mass_scale, positive, "> 0");
    d.plant_length_scale = read_range(*t, "dispersion", "plant_length_scale", d.plant_length_scale, positive, "> 0");
    d.thrust_scale = read_range(*t, "dispersion", "thrust_scale", d.thrust_scale, positive, "> 0");
    d.thrust_bias = read_range(*t, "dispersion", "thrust_bias", d.thrust_bias, any, "finite");
    d.nozzle_bias = read_range(*t, "dispersion", "nozzle_bias", d.nozzle_bias, nozzle, "in (-pi/2, pi/2)");
    d.wind_x = read_range(*t, "dispersion", "wind_x", d.wind_x, any, "finite");
    d.wind_y = read_range(*t, "dispersion", "wind_y", d.wind_y, any, "finite");
    d.torque = read_range(*t, "dispersion", "torque", d.torque, any, "finite");
    d.gust_x = read_range(*t, "dispersion", "gust_x", d.gust_x, any, "finite");
    d.gust_y = read_range(*t, "dispersion", "gust_y", d.gust_y, any, "finite");
    d.gust_start = read_range(*t, "dispersion", "gust_start", d.gust_start, non_negative, ">= 0");
    d.gust_duration = read_range(*t, "dispersion", "gust_duration", d.gust_duration, non_negative, ">= 0");
    d.noise_scale = read_range(*t, "dispersion", "noise_scale", d.noise_scale, non_negative, ">= 0");
    d.delay_ticks = read_range(*t, "dispersion", "delay_ticks", d.delay_ticks, delay, "an integer in [0, 1000]", true);
    const auto lag = [](double v) { return v >= 0.0 && v <= 10.0; };
    d.wind_speed_x = read_range(*t, "dispersion", "wind_speed_x", d.wind_speed_x, any, "finite");
    d.wind_speed_y = read_range(*t, "dispersion", "wind_speed_y", d.wind_speed_y, any, "finite");
    d.turbulence_std = read_range(*t, "dispersion", "turbulence_std", d.turbulence_std, non_negative, ">= 0");
    d.sensor_delay_ticks = read_range(*t, "dispersion", "sensor_delay_ticks", d.sensor_delay_ticks, delay,
                                      "an integer in [0, 1000]", true);
    d.thrust_lag = read_range(*t, "dispersion", "thrust_lag", d.thrust_lag, lag, "in [0, 10]");
    d.nozzle_lag = read_range(*t, "dispersion", "nozzle_lag", d.nozzle_lag, lag, "in [0, 10]");
    d.gust_speed_x = read_range(*t, "dispersion", "gust_speed_x", d.gust_speed_x, any, "finite");
    d.gust_speed_y = read_range(*t, "dispersion", "gust_speed_y", d.gust_speed_y, any, "finite");
    if (const toml::node* n = t->get("noise_std")) {
      const toml::array* a = n->as_array();
      if (a == nullptr || a->size() != static_cast<std::size_t>(kStateSize)) {
        fail(*n, "dispersion.noise_std", ScenarioErrorKind::WrongLength, "dispersion.noise_std must be 6 numbers");
      }
      for (int i = 0; i < kStateSize; ++i) {
        const std::string name = "dispersion.noise_std[" + std::to_string(i) + "]";
        d.noise_std(i) = number((*a)[static_cast<std::size_t>(i)], name);
        if (d.noise_std(i) < 0.0) {
          fail((*a)[static_cast<std::size_t>(i)], name, ScenarioErrorKind::OutOfRange, name + " must be >= 0");
        }
      }
    }
  }

  // Every run's scenario must be valid: checked at the 64 corners of the initial box, each with every
  // dispersion at its lower and at its upper end (the checks are per value, or monotone in |alpha| and y
  // like the lowest point of the body, so the corners cover the box).
  void check_extremes(const Campaign& c);

  const toml::table& root_;
  std::string source_;
};

}  // namespace

namespace {
void CampaignReader::check_extremes(const Campaign& c) {
  for (const bool high : {false, true}) {
    for (int corner = 0; corner < (1 << kStateSize); ++corner) {
      Scenario s = apply_dispersion_extreme(c, high);
      for (int i = 0; i < kStateSize; ++i) {
        const Range& r = c.initial.state[static_cast<std::size_t>(i)];
        s.initial.state(i) = ((corner >> i) & 1) != 0 ? r.hi : r.lo;
      }
      try {
        validate(s);
      } catch (const ScenarioError& e) {
        throw ScenarioError(e.kind(), source_, e.key(), 0, 0,
                            std::string("the campaign reaches an invalid scenario (a corner of [initial], ") +
                                (high ? "upper" : "lower") + " ends of [dispersion]): " + e.detail());
      }
    }
  }
}
}  // namespace

std::vector<std::string> builtin_campaign_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : builtins()) {
    names.push_back(name);
  }
  return names;
}

Campaign parse_campaign(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw ScenarioError(ScenarioErrorKind::Syntax, source, "", static_cast<int>(begin.line),
                        static_cast<int>(begin.column), "TOML syntax error: " + std::string(e.description()));
  }
  CampaignReader reader(root, source);
  return reader.read(std::string(text));
}

Campaign load_campaign(const std::string& name_or_path) {
  const auto it = builtins().find(name_or_path);
  if (it != builtins().end()) {
    Campaign c = parse_campaign(it->second, "built-in campaign '" + name_or_path + "'");
    c.source = "built-in";
    return c;
  }
  std::ifstream in(name_or_path, std::ios::binary);
  if (!in) {
    std::string names;
    for (const std::string& n : builtin_campaign_names()) {
      names += (names.empty() ? "" : ", ") + n;
    }
    throw ScenarioError(ScenarioErrorKind::Io, name_or_path, "", 0, 0,
                        "--campaign: not a built-in campaign (" + names + ") nor a readable file");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_campaign(buffer.str(), name_or_path);
}

}  // namespace rocket::sim::mc
