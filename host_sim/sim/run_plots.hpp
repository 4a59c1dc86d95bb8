// PNG figures of a run directory (DIR/log.csv + DIR/summary.json), drawn by scripts/plots/plot_run.py
// (matplotlib) in a child process.
#pragma once

#include <string>
#include <vector>

namespace rocket::sim {

// The interpreter and the script that draw the figures.
struct PlotCommand {
  std::string python;  // python3 that has matplotlib; empty: none was found at configure time
  std::string script;  // path of scripts/plots/plot_run.py
};

// The configured command: ROCKET_PLOT_PYTHON and ROCKET_PLOT_SCRIPT (host_sim/sim/run_plots.cmake).
PlotCommand default_plot_command();

struct PlotResult {
  bool written = false;
  std::vector<std::string> files;  // PNG paths the script wrote (when written)
  std::string warning;             // one line: why no figures were written (empty when written)
};

// Runs `python script DIR --out DIR` and waits for it. The child's stdout (the written file names) and stderr
// (its one-line error) are captured, never forwarded, so the caller's stdout and stderr stay its own.
// Never throws for a missing interpreter, script or matplotlib, or a failing script: see PlotResult::warning.
PlotResult write_run_plots(const std::string& dir, const PlotCommand& command);

}  // namespace rocket::sim
