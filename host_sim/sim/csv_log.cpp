#include "host_sim/sim/csv_log.hpp"

#include <cmath>

#include "host_sim/common/format.hpp"

namespace rocket::sim {

const std::vector<std::string>& csv_columns() {
  // clang-format off
  static const std::vector<std::string> columns = {
      "t",                                                                               // tick time
      "x",          "y",          "alpha",      "vx",      "vy",      "alpha_rate",       // true state
      "thrust",     "nozzle",                                                            // applied command
      "pred_x",     "pred_y",     "pred_alpha", "pred_vx", "pred_vy", "pred_alpha_rate",  // prediction
      "status",     "iterations", "solve_us",   "cost",    "kkt",                         // controller
      "thrust_cmd", "nozzle_cmd",                                                        // raw command
      "meas_x",     "meas_y",     "meas_alpha", "meas_vx", "meas_vy", "meas_alpha_rate",  // measurement
      "lowest_point", "solver_us", "nonfinite", "out_of_bounds", "plant_clamped"};       // extras
  // clang-format on
  return columns;
}

namespace {

// A finite number, or an empty cell.
std::string cell(double v) { return std::isnan(v) ? std::string() : format_double(v); }

// Quotes a text cell when it contains a separator, quote or line break.
std::string text_cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) {
    return s;
  }
  std::string out = "\"";
  for (const char c : s) {
    out += c;
    if (c == '"') {
      out += '"';
    }
  }
  return out + "\"";
}

}  // namespace

void write_csv_header(std::ostream& out) {
  const auto& cols = csv_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    out << (i == 0 ? "" : ",") << cols[i];
  }
  out << '\n';
}

void write_csv_row(std::ostream& out, const TickRecord& r) {
  out << cell(r.t);
  for (int i = 0; i < kStateSize; ++i) {
    out << ',' << cell(r.state(i));
  }
  out << ',' << cell(r.applied(0)) << ',' << cell(r.applied(1));
  for (int i = 0; i < kStateSize; ++i) {
    out << ',' << (r.predicted_next ? cell((*r.predicted_next)(i)) : std::string());
  }
  out << ',' << text_cell(r.status) << ',' << r.iterations << ',' << cell(r.step_us) << ',' << cell(r.cost) << ','
      << cell(r.kkt);
  // Raw command: non-finite values are written as nan / inf so they stay visible.
  out << ',' << format_double(r.command(0)) << ',' << format_double(r.command(1));
  for (int i = 0; i < kStateSize; ++i) {
    out << ',' << cell(r.measurement(i));
  }
  out << ',' << cell(r.lowest_point) << ',' << cell(r.solver_us) << ',' << (r.nonfinite ? 1 : 0) << ','
      << (r.out_of_bounds ? 1 : 0) << ',' << (r.plant_clamped ? 1 : 0) << '\n';
}

void write_csv_log(std::ostream& out, const std::vector<TickRecord>& log) {
  write_csv_header(out);
  for (const TickRecord& r : log) {
    write_csv_row(out, r);
  }
}

}  // namespace rocket::sim
