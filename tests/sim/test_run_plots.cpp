// Figures of a run directory: write_run_plots runs scripts/plots/plot_run.py and reports, never throws, when
// it cannot; write_run_outputs keeps the CSV and JSON whatever happens to the figures.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/sim/run_output.hpp"
#include "host_sim/sim/run_plots.hpp"
#include "host_sim/sim/simulator.hpp"
#include "sim_test_util.hpp"

namespace rocket::sim {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / "sim_run_plots" / name;
  fs::remove_all(dir);
  return dir;
}

// 0.5 s of a scripted run that reports a prediction on every other tick.
SimulationResult short_run(Scenario& s) {
  s.simulation.t_max = 0.5;
  test::ScriptedController c([](int tick, double, const Vec6& m) {
    ControllerOutput out = test::command(300.0, 0.01);
    if (tick % 2 == 0) {
      out.predicted_next = m;
    }
    out.iterations = 1;
    return out;
  });
  auto plant = make_plant("rk4", s);
  SimulationOptions opt;
  opt.record_log = true;
  opt.controller_name = "scripted";
  return simulate(s, c, *plant, opt);
}

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

// First 8 bytes of a PNG file, and a size beyond a bare header.
void expect_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  ASSERT_TRUE(in) << p;
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
  EXPECT_GT(fs::file_size(p), 1000U) << p;
}

TEST(SimPlots, ConfiguredCommandPointsAtTheScript) {
  const PlotCommand c = default_plot_command();
  EXPECT_EQ(fs::path(c.script).filename(), "plot_run.py");
  EXPECT_TRUE(fs::exists(c.script)) << c.script;
}

TEST(SimPlots, MissingInterpreterKeepsTheData) {
  Scenario s = reference_scenario();
  const SimulationResult r = short_run(s);
  const fs::path dir = fresh_dir("no_python");
  const PlotResult p =
      write_run_outputs(dir.string(), s, r, PlotCommand{"/nonexistent/python3", default_plot_command().script});
  EXPECT_FALSE(p.written);
  EXPECT_TRUE(p.files.empty());
  EXPECT_TRUE(one_line(p.warning)) << p.warning;
  EXPECT_NE(p.warning.find("/nonexistent/python3"), std::string::npos) << p.warning;
  EXPECT_GT(fs::file_size(dir / "log.csv"), 0U);
  EXPECT_GT(fs::file_size(dir / "summary.json"), 0U);
  EXPECT_FALSE(fs::exists(dir / "trajectory.png"));
}

TEST(SimPlots, NoConfiguredInterpreterIsAWarning) {
  const PlotResult p = write_run_plots(fresh_dir("empty_command").string(), PlotCommand{});
  EXPECT_FALSE(p.written);
  EXPECT_TRUE(one_line(p.warning)) << p.warning;
  EXPECT_NE(p.warning.find("matplotlib"), std::string::npos) << p.warning;
}

TEST(SimPlots, MissingScriptIsAWarning) {
  const PlotResult p = write_run_plots(fresh_dir("no_script").string(), PlotCommand{"/bin/sh", "/nonexistent/plot.py"});
  EXPECT_FALSE(p.written);
  EXPECT_NE(p.warning.find("/nonexistent/plot.py"), std::string::npos) << p.warning;
}

// Whether the configured interpreter has matplotlib (configure-time check); in CI it must have.
bool plotting_available() {
#if ROCKET_PLOT_HAS_MATPLOTLIB
  return true;
#else
  return false;
#endif
}

#define REQUIRE_MATPLOTLIB()                                                                             \
  do {                                                                                                   \
    if (!plotting_available()) {                                                                         \
      if (std::getenv("CI") != nullptr) {                                                                \
        FAIL() << "CI is set but the configured python has no matplotlib (install python3-matplotlib)"; \
      }                                                                                                  \
      GTEST_SKIP() << "no python3 with matplotlib at configure time (apt-get install python3-matplotlib)";      \
    }                                                                                                    \
  } while (false)

TEST(SimPlots, MalformedLogIsAOneLineWarning) {
  REQUIRE_MATPLOTLIB();
  const fs::path dir = fresh_dir("malformed");
  fs::create_directories(dir);
  std::ofstream(dir / "log.csv") << "t,x,y\n0,1\n";
  const PlotResult p = write_run_plots(dir.string(), default_plot_command());
  EXPECT_FALSE(p.written);
  EXPECT_TRUE(one_line(p.warning)) << p.warning;
  EXPECT_NE(p.warning.find("log.csv"), std::string::npos) << p.warning;
  EXPECT_NE(p.warning.find("exit 2"), std::string::npos) << p.warning;
}

TEST(SimPlots, RunOutputsIncludeThePngs) {
  REQUIRE_MATPLOTLIB();
  Scenario s = reference_scenario();
  const SimulationResult r = short_run(s);
  const fs::path dir = fresh_dir("pngs");
  const PlotResult p = write_run_outputs(dir.string(), s, r);
  ASSERT_TRUE(p.written) << p.warning;
  EXPECT_TRUE(p.warning.empty());
  ASSERT_EQ(p.files.size(), 3U);  // a 0.5 s run: no first/last 35 s windows, no comparison
  for (const char* name : {"panels.png", "trajectory.png", "solve_time.png"}) {
    expect_png(dir / name);
  }
  EXPECT_EQ(fs::path(p.files[0]).filename(), "panels.png");
}

}  // namespace
}  // namespace rocket::sim
