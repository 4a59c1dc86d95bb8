// Self-contained SVG plots of one run (no plotting dependency): trajectory, states, inputs and solve time.
#pragma once

#include <string>
#include <vector>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim {

// One plot line: points (x[i], y[i]); non-finite points break the line.
struct PlotSeries {
  std::vector<double> x;
  std::vector<double> y;
  std::string label;
  std::string color = "#1f77b4";
  bool dashed = false;
};

struct PlotPanel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
};

// SVG document with the panels on a grid of `columns` columns.
std::string render_svg(const std::vector<PlotPanel>& panels, int columns);

// The standard panels of a run: y over x (with the pad), x, y, alpha, vx, vy, alpha_rate, thrust and nozzle
// (with the [vehicle] limits) and Controller::step time over t; the touchdown state is appended when present.
std::vector<PlotPanel> run_panels(const Scenario& scenario, const SimulationResult& result);

}  // namespace rocket::sim
