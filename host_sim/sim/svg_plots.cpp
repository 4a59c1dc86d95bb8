#include "host_sim/sim/svg_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "host_sim/common/format.hpp"

namespace rocket::sim {
namespace {

constexpr double kPanelWidth = 480.0;   // [px]
constexpr double kPanelHeight = 270.0;  // [px]
constexpr double kLeft = 64.0;          // [px] plot-area margins inside a panel
constexpr double kRight = 16.0;
constexpr double kTop = 28.0;
constexpr double kBottom = 40.0;

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  void finish() {
    if (!(lo <= hi)) {
      lo = 0.0;
      hi = 1.0;
    }
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
      const double pad = std::max(1.0, std::abs(hi)) * 0.1;
      lo -= pad;
      hi += pad;
    }
  }
};

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about 5 intervals over the range.
double tick_step(double span) {
  const double raw = span / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double nice = norm < 1.5 ? 1.0 : norm < 3.5 ? 2.0 : norm < 7.5 ? 5.0 : 10.0;
  return nice * mag;
}

std::string tick_label(double v, double step) {
  if (std::abs(v) < step * 1e-6) {
    v = 0.0;
  }
  const double rounded = std::round(v / step) * step;
  std::ostringstream os;
  os.precision(6);
  os << rounded;
  return os.str();
}

void render_panel(std::ostringstream& svg, const PlotPanel& panel, double ox, double oy) {
  Range xr;
  Range yr;
  for (const PlotSeries& s : panel.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
    }
  }
  xr.finish();
  yr.finish();
  const double x_step = tick_step(xr.hi - xr.lo);
  const double y_step = tick_step(yr.hi - yr.lo);
  xr.lo = std::floor(xr.lo / x_step) * x_step;
  xr.hi = std::ceil(xr.hi / x_step) * x_step;
  yr.lo = std::floor(yr.lo / y_step) * y_step;
  yr.hi = std::ceil(yr.hi / y_step) * y_step;

  const double pw = kPanelWidth - kLeft - kRight;
  const double ph = kPanelHeight - kTop - kBottom;
  const double px0 = ox + kLeft;
  const double py0 = oy + kTop;
  auto sx = [&](double x) { return px0 + (x - xr.lo) / (xr.hi - xr.lo) * pw; };
  auto sy = [&](double y) { return py0 + ph - (y - yr.lo) / (yr.hi - yr.lo) * ph; };

  svg << "<g>\n";
  svg << "<text x=\"" << ox + kPanelWidth / 2 << "\" y=\"" << oy + 18
      << "\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">" << escape(panel.title) << "</text>\n";
  svg << "<rect x=\"" << px0 << "\" y=\"" << py0 << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double v = xr.lo; v <= xr.hi + 0.5 * x_step; v += x_step) {
    const double X = sx(v);
    svg << "<line x1=\"" << X << "\" y1=\"" << py0 << "\" x2=\"" << X << "\" y2=\"" << py0 + ph
        << "\" stroke=\"#ddd\"/>\n";
    svg << "<text x=\"" << X << "\" y=\"" << py0 + ph + 14 << "\" text-anchor=\"middle\" font-size=\"10\">"
        << tick_label(v, x_step) << "</text>\n";
  }
  for (double v = yr.lo; v <= yr.hi + 0.5 * y_step; v += y_step) {
    const double Y = sy(v);
    svg << "<line x1=\"" << px0 << "\" y1=\"" << Y << "\" x2=\"" << px0 + pw << "\" y2=\"" << Y
        << "\" stroke=\"#ddd\"/>\n";
    svg << "<text x=\"" << px0 - 4 << "\" y=\"" << Y + 3 << "\" text-anchor=\"end\" font-size=\"10\">"
        << tick_label(v, y_step) << "</text>\n";
  }
  svg << "<text x=\"" << px0 + pw / 2 << "\" y=\"" << oy + kPanelHeight - 6
      << "\" text-anchor=\"middle\" font-size=\"11\">" << escape(panel.x_label) << "</text>\n";
  svg << "<text x=\"" << ox + 12 << "\" y=\"" << py0 + ph / 2 << "\" text-anchor=\"middle\" font-size=\"11\" "
      << "transform=\"rotate(-90 " << ox + 12 << " " << py0 + ph / 2 << ")\">" << escape(panel.y_label) << "</text>\n";

  double legend_y = py0 + 12;
  for (const PlotSeries& s : panel.series) {
    const std::string style = std::string("fill=\"none\" stroke=\"") + s.color + "\" stroke-width=\"1.5\"" +
                              (s.dashed ? " stroke-dasharray=\"5,4\"" : "");
    if (s.x.size() == 1) {
      if (std::isfinite(s.x[0]) && std::isfinite(s.y[0])) {
        svg << "<circle cx=\"" << sx(s.x[0]) << "\" cy=\"" << sy(s.y[0]) << "\" r=\"4\" fill=\"" << s.color << "\"/>\n";
      }
    } else {
      std::ostringstream pts;
      std::size_t n_pts = 0;
      auto flush = [&]() {
        if (n_pts > 1) {
          svg << "<polyline " << style << " points=\"" << pts.str() << "\"/>\n";
        }
        pts.str("");
        n_pts = 0;
      };
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          flush();
          continue;
        }
        pts << sx(s.x[i]) << ',' << sy(s.y[i]) << ' ';
        ++n_pts;
      }
      flush();
    }
    if (!s.label.empty()) {
      svg << "<text x=\"" << px0 + pw - 6 << "\" y=\"" << legend_y << "\" text-anchor=\"end\" font-size=\"10\" fill=\""
          << s.color << "\">" << escape(s.label) << "</text>\n";
      legend_y += 12;
    }
  }
  svg << "</g>\n";
}

PlotSeries constant_line(double t0, double t1, double v, const std::string& label) {
  PlotSeries s;
  s.x = {t0, t1};
  s.y = {v, v};
  s.label = label;
  s.color = "#d62728";
  s.dashed = true;
  return s;
}

}  // namespace

std::string render_svg(const std::vector<PlotPanel>& panels, int columns) {
  columns = std::max(1, columns);
  const int rows =
      static_cast<int>((panels.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns));
  std::ostringstream svg;
  svg.precision(6);
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kPanelWidth * columns << "\" height=\""
      << kPanelHeight * std::max(rows, 1) << "\" font-family=\"sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int col = static_cast<int>(i % static_cast<std::size_t>(columns));
    const int row = static_cast<int>(i / static_cast<std::size_t>(columns));
    render_panel(svg, panels[i], kPanelWidth * col, kPanelHeight * row);
  }
  svg << "</svg>\n";
  return svg.str();
}

std::vector<PlotPanel> run_panels(const Scenario& scenario, const SimulationResult& result) {
  const auto& log = result.log;
  const auto& td = result.report.touchdown;
  std::vector<double> t;
  for (const TickRecord& r : log) {
    t.push_back(r.t);
  }
  if (td) {
    t.push_back(td->t);
  }
  const double t0 = t.empty() ? 0.0 : t.front();
  const double t1 = t.empty() ? 1.0 : t.back();

  auto state_series = [&](int index, double touchdown_value) {
    PlotSeries s;
    s.x = t;
    for (const TickRecord& r : log) {
      s.y.push_back(r.state(index));
    }
    if (td) {
      s.y.push_back(touchdown_value);
    }
    return s;
  };

  std::vector<PlotPanel> panels;
  {
    PlotPanel p{"trajectory", "x [m]", "y [m]", {}};
    PlotSeries path = state_series(gen::kY, td ? td->y : 0.0);
    path.x.clear();
    for (const TickRecord& r : log) {
      path.x.push_back(r.state(gen::kX));
    }
    if (td) {
      path.x.push_back(td->x);
    }
    p.series.push_back(path);
    PlotSeries pad;
    pad.x = {scenario.target.x};
    pad.y = {0.0};
    pad.label = "pad";
    pad.color = "#2ca02c";
    p.series.push_back(pad);
    panels.push_back(p);
  }
  const char* names[] = {"x", "y", "alpha", "vx", "vy", "alpha_rate"};
  const char* units[] = {"m", "m", "rad", "m/s", "m/s", "rad/s"};
  const double td_values[] = {td ? td->x : 0.0,  td ? td->y : 0.0,  td ? td->alpha : 0.0,
                              td ? td->vx : 0.0, td ? td->vy : 0.0, td ? td->alpha_rate : 0.0};
  for (int i = 0; i < kStateSize; ++i) {
    PlotPanel p{names[i], "t [s]", std::string(names[i]) + " [" + units[i] + "]", {}};
    p.series.push_back(state_series(i, td_values[i]));
    if (i == gen::kX) {
      p.series.push_back(constant_line(t0, t1, scenario.target.x, "pad"));
    }
    panels.push_back(p);
  }
  auto input_panel = [&](int index, const char* title, const char* unit, double lo, double hi) {
    PlotPanel p{title, "t [s]", std::string(title) + " [" + unit + "]", {}};
    PlotSeries s;
    for (const TickRecord& r : log) {
      // Zero-order hold: a step at every tick.
      s.x.push_back(r.t);
      s.y.push_back(r.applied(index));
      s.x.push_back(r.t + 1.0 / scenario.simulation.rate_hz);
      s.y.push_back(r.applied(index));
    }
    s.label = "applied";
    p.series.push_back(s);
    p.series.push_back(constant_line(t0, t1, lo, "limits"));
    p.series.push_back(constant_line(t0, t1, hi, ""));
    panels.push_back(p);
  };
  input_panel(gen::kThrust, "thrust", "N", scenario.vehicle.thrust_min, scenario.vehicle.thrust_max);
  input_panel(gen::kNozzle, "nozzle", "rad", -scenario.vehicle.nozzle_max, scenario.vehicle.nozzle_max);
  {
    PlotPanel p{"controller step time", "t [s]", "step [us]", {}};
    PlotSeries s;
    for (const TickRecord& r : log) {
      s.x.push_back(r.t);
      s.y.push_back(r.step_us);
    }
    p.series.push_back(s);
    panels.push_back(p);
  }
  return panels;
}

}  // namespace rocket::sim
