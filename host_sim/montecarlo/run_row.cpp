#include "host_sim/montecarlo/run_row.hpp"

#include <cstdio>
#include <cstdlib>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace rocket::sim::mc {
namespace {

// 17 significant digits: reads back to the same double.
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) {
    return s;
  }
  std::string q = "\"";
  for (const char c : s) {
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return q + "\"";
}

const std::vector<std::string>& columns() {
  static const std::vector<std::string> c = {
      "run",         "seed",          "outcome",     "x0",          "y0",           "alpha0",
      "vx0",         "vy0",           "alpha_rate0", "plant_mass",  "plant_length", "thrust_scale",
      "thrust_bias", "nozzle_bias",   "wind_x",      "wind_y",      "torque",       "gust_x",
      "gust_y",      "gust_start",    "gust_duration", "noise_scale", "delay_ticks", "wind_speed_x",
      "wind_speed_y", "turbulence_std", "sensor_delay_ticks", "thrust_lag", "nozzle_lag", "gust_speed_x",
      "gust_speed_y", "td_t",
      "td_x_err",    "td_vx",         "td_vy",       "td_alpha",    "td_alpha_rate", "min_height",
      "fuel_impulse", "fuel_used",    "nis_mean", "nis_dof", "nis_samples", "mass_error", "ticks",       "nonfinite_commands", "command_bounds_violated",
      "plant_clamps", "statuses",     "failed_checks", "detail"};
  return c;
}

// Splits one CSV record (RFC 4180 quoting; no newlines inside fields).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

RunRow make_row(const RunSpec& spec, std::uint64_t seed, const SimulationReport& r) {
  RunRow row;
  row.run = spec.index;
  row.seed = seed;
  row.outcome = to_string(r.outcome);
  row.initial = spec.scenario.initial.state;
  row.dispersion = spec.dispersion;
  row.touchdown = r.touchdown;
  row.min_height = r.min_height;
  row.fuel_impulse = r.thrust_impulse;
  row.fuel_used = r.fuel_used;
  if (r.estimator) {
    row.nis_mean = r.estimator->nis_mean;
    row.nis_dof = r.estimator->nis_dof;
    row.nis_samples = r.estimator->corrections;
    row.mass_error = r.estimator->mass - r.estimator->plant_mass;
  }
  row.ticks = r.ticks;
  row.nonfinite_commands = r.nonfinite_commands;
  row.command_bounds_violated = r.command_bounds_violated;
  row.plant_clamps = r.plant_clamps;
  for (const auto& [name, count] : r.status_counts) {
    row.statuses += (row.statuses.empty() ? "" : ";") + name + ":" + std::to_string(count);
  }
  for (const std::string& k : r.failed_checks) {
    row.failed_checks += (row.failed_checks.empty() ? "" : ";") + k;
  }
  row.detail = r.outcome_detail;
  row.wall_s = r.wall_time_s;
  row.worst_tick_us = r.solve_us.max;
  return row;
}

std::string csv_header() {
  std::string h;
  for (const std::string& c : columns()) {
    h += (h.empty() ? "" : ",") + c;
  }
  return h;
}

void write_csv_row(std::ostream& out, const RunRow& r) {
  const RunDispersion& d = r.dispersion;
  const auto opt = [](bool has, double v) { return has ? exact(v) : std::string(); };
  const bool td = r.touchdown.has_value();
  const TouchdownReport t = td ? *r.touchdown : TouchdownReport{};
  out << r.run << ',' << r.seed << ',' << r.outcome;
  for (int i = 0; i < kStateSize; ++i) {
    out << ',' << exact(r.initial(i));
  }
  for (const double v : {d.plant_mass, d.plant_length, d.thrust_scale, d.thrust_bias, d.nozzle_bias, d.wind_x,
                         d.wind_y, d.torque, d.gust_x, d.gust_y, d.gust_start, d.gust_duration, d.noise_scale}) {
    out << ',' << exact(v);
  }
  out << ',' << d.delay_ticks;
  for (const double v : {d.wind_speed_x, d.wind_speed_y, d.turbulence_std}) {
    out << ',' << exact(v);
  }
  out << ',' << d.sensor_delay_ticks << ',' << exact(d.thrust_lag) << ',' << exact(d.nozzle_lag) << ','
      << exact(d.gust_speed_x) << ',' << exact(d.gust_speed_y);
  for (const double v : {t.t, t.x_err, t.vx, t.vy, t.alpha, t.alpha_rate}) {
    out << ',' << opt(td, v);
  }
  out << ',' << exact(r.min_height) << ',' << exact(r.fuel_impulse) << ','
      << opt(r.fuel_used.has_value(), r.fuel_used.value_or(0.0)) << ','
      << opt(r.nis_mean.has_value(), r.nis_mean.value_or(0.0)) << ',' << r.nis_dof << ',' << r.nis_samples << ','
      << opt(r.mass_error.has_value(), r.mass_error.value_or(0.0)) << ',' << r.ticks << ',' << r.nonfinite_commands
      << ',' << r.command_bounds_violated << ',' << r.plant_clamps << ',' << quoted(r.statuses) << ','
      << quoted(r.failed_checks) << ',' << quoted(r.detail) << '\n';
}

std::vector<RunRow> read_csv_rows(std::istream& in, const std::string& source) {
  std::string line;
  if (!std::getline(in, line) || line != csv_header()) {
    throw std::runtime_error(source + ": not a rows.csv of this version (header differs)");
  }
  std::vector<RunRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) {
      continue;
    }
    const std::vector<std::string> f = split(line);
    const std::string where = source + ":" + std::to_string(line_no);
    if (f.size() != columns().size()) {
      throw std::runtime_error(where + ": expected " + std::to_string(columns().size()) + " fields, got " +
                               std::to_string(f.size()));
    }
    std::size_t i = 0;
    const auto num = [&]() {
      const std::string& s = f[i++];
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size()) {
        throw std::runtime_error(where + ": column " + columns()[i - 1] + ": not a number '" + s + "'");
      }
      return v;
    };
    const auto integer = [&]() {
      const std::string& s = f[i++];
      char* end = nullptr;
      const long long v = std::strtoll(s.c_str(), &end, 10);
      if (s.empty() || end != s.c_str() + s.size()) {
        throw std::runtime_error(where + ": column " + columns()[i - 1] + ": not an integer '" + s + "'");
      }
      return static_cast<std::int64_t>(v);
    };
    RunRow r;
    r.run = integer();
    {
      const std::string& s = f[i++];
      char* end = nullptr;
      r.seed = std::strtoull(s.c_str(), &end, 10);
      if (s.empty() || end != s.c_str() + s.size()) {
        throw std::runtime_error(where + ": column seed: not an integer '" + s + "'");
      }
    }
    r.outcome = f[i++];
    for (int k = 0; k < kStateSize; ++k) {
      r.initial(k) = num();
    }
    RunDispersion& d = r.dispersion;
    for (double* v : {&d.plant_mass, &d.plant_length, &d.thrust_scale, &d.thrust_bias, &d.nozzle_bias, &d.wind_x,
                      &d.wind_y, &d.torque, &d.gust_x, &d.gust_y, &d.gust_start, &d.gust_duration, &d.noise_scale}) {
      *v = num();
    }
    d.delay_ticks = static_cast<int>(integer());
    for (double* v : {&d.wind_speed_x, &d.wind_speed_y, &d.turbulence_std}) {
      *v = num();
    }
    d.sensor_delay_ticks = static_cast<int>(integer());
    d.thrust_lag = num();
    d.nozzle_lag = num();
    d.gust_speed_x = num();
    d.gust_speed_y = num();
    if (!f[i].empty()) {
      TouchdownReport t;
      for (double* v : {&t.t, &t.x_err, &t.vx, &t.vy, &t.alpha, &t.alpha_rate}) {
        *v = num();
      }
      r.touchdown = t;
    } else {
      i += 6;
    }
    r.min_height = num();
    r.fuel_impulse = num();
    if (!f[i].empty()) {
      r.fuel_used = num();
    } else {
      ++i;
    }
    if (!f[i].empty()) {
      r.nis_mean = num();
    } else {
      ++i;
    }
    r.nis_dof = static_cast<int>(integer());
    r.nis_samples = integer();
    if (!f[i].empty()) {
      r.mass_error = num();
    } else {
      ++i;
    }
    r.ticks = integer();
    r.nonfinite_commands = integer();
    r.command_bounds_violated = integer();
    r.plant_clamps = integer();
    r.statuses = f[i++];
    r.failed_checks = f[i++];
    r.detail = f[i++];
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace rocket::sim::mc
