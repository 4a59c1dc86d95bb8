#include "host_sim/cli/human_summary.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace rocket::sim::cli {
namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void tolerance_line(std::ostream& out, const char* name, double value, double tolerance, const char* unit) {
  const bool ok = std::abs(value) <= tolerance;
  out << "  " << name << std::string(12 - std::string(name).size(), ' ') << fmt("%+12.4f", value) << " " << unit
      << std::string(6 - std::string(unit).size(), ' ') << "  tol " << fmt("%-8g", tolerance)
      << (ok ? "  ok" : "  FAIL") << '\n';
}

}  // namespace

void print_human_summary(std::ostream& out, const SimulationReport& r) {
  out << "scenario    " << r.scenario;
  out << (r.scenario_file.empty() ? std::string(" (built-in)") : " (" + r.scenario_file + ")") << '\n';
  out << "controller  " << r.controller << "    plant " << r.plant << "    rate " << fmt("%g", r.rate_hz)
      << " Hz    plant step " << fmt("%g", r.plant_step * 1e3) << " ms\n";
  out << "outcome     " << to_string(r.outcome);
  if (!r.outcome_detail.empty()) {
    out << "  (" << r.outcome_detail << ")";
  }
  out << '\n';
  if (r.touchdown) {
    const TouchdownReport& td = *r.touchdown;
    out << "touchdown   t = " << fmt("%.4f", td.t) << " s (t_max " << fmt("%g", r.tolerances.t_max)
        << " s), x = " << fmt("%.4f", td.x) << " m (pad " << fmt("%g", r.target_x) << " m)\n";
    tolerance_line(out, "x_err", td.x_err, r.tolerances.x_err, "m");
    tolerance_line(out, "vx", td.vx, r.tolerances.vx, "m/s");
    tolerance_line(out, "vy", td.vy, r.tolerances.vy, "m/s");
    tolerance_line(out, "alpha", td.alpha, r.tolerances.alpha, "rad");
    tolerance_line(out, "alpha_rate", td.alpha_rate, r.tolerances.alpha_rate, "rad/s");
    if (r.upright_after_contact) {
      out << "  upright          " << (*r.upright_after_contact ? "yes" : "no ") << " for "
          << fmt("%g", r.tolerances.upright_time) << " s after contact   " << (*r.upright_after_contact ? "ok" : "FAIL")
          << '\n';
    }
  } else {
    out << "touchdown   none; final t = " << fmt("%.3f", r.t_end) << " s, x_err = " << fmt("%+.3f", r.final_x_err)
        << " m, y = " << fmt("%.3f", r.final_state(1)) << " m\n";
  }
  const double min_height = std::abs(r.min_height) < 1e-9 ? 0.0 : r.min_height;  // no "-0.0000"
  out << "min height  " << fmt("%.4f", min_height) << " m (lowest base corner)\n";
  out << "thrust      impulse " << fmt("%.0f", r.thrust_impulse) << " N s";
  if (r.fuel_used) {
    out << "    fuel used " << fmt("%.3f", *r.fuel_used) << " kg";
  }
  out << '\n';
  out << "ticks       " << r.ticks << "    command bounds violated " << r.command_bounds_violated
      << "    non-finite commands " << r.nonfinite_commands << "    plant clamps " << r.plant_clamps << '\n';
  out << "step time   median " << fmt("%.1f", r.solve_us.median) << " us    p99 " << fmt("%.1f", r.solve_us.p99)
      << " us    max " << fmt("%.1f", r.solve_us.max) << " us\n";
  out << "status     ";
  for (const auto& [status, count] : r.status_counts) {
    out << " " << status << ": " << count;
  }
  out << '\n';
  if (r.prediction_error_max) {
    out << "prediction  max |predicted - true| next state:";
    for (int i = 0; i < 6; ++i) {
      out << " " << fmt("%.3g", (*r.prediction_error_max)(i));
    }
    out << '\n';
  }
}

}  // namespace rocket::sim::cli
