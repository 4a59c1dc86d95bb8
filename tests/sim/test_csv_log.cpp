// Per-tick CSV log: header, one row per tick, consistent columns, empty cells for values not reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/sim/csv_log.hpp"
#include "host_sim/sim/run_output.hpp"
#include "host_sim/sim/simulator.hpp"
#include "sim_test_util.hpp"

namespace rocket::sim {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') {
    out.emplace_back();
  }
  return out;
}

SimulationResult short_run(Scenario& s) {
  s.simulation.t_max = 0.5;
  test::ScriptedController c([](int tick, double, const Vec6& m) {
    ControllerOutput out = test::command(300.0, 0.01);
    if (tick % 2 == 0) {
      out.predicted_next = m;
      out.kkt = 1e-7;
    }
    out.iterations = 2;
    return out;
  });
  auto plant = make_plant("rk4", s);
  return simulate(s, c, *plant);
}

TEST(SimCsv, HeaderAndOneRowPerTick) {
  Scenario s = reference_scenario();
  const SimulationResult r = short_run(s);
  ASSERT_EQ(r.report.ticks, 25);
  std::ostringstream out;
  write_csv_log(out, r.log);
  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = split(line);
  const std::vector<std::string> expected_start = {"t",      "x",          "y",        "alpha",   "vx",
                                                   "vy",     "alpha_rate", "thrust",   "nozzle",  "pred_x",
                                                   "pred_y", "pred_alpha", "pred_vx",  "pred_vy", "pred_alpha_rate",
                                                   "status", "iterations", "solve_us", "cost",    "kkt"};
  ASSERT_GE(header.size(), expected_start.size());
  for (std::size_t i = 0; i < expected_start.size(); ++i) {
    EXPECT_EQ(header[i], expected_start[i]);
  }
  EXPECT_EQ(header, csv_columns());
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    EXPECT_DOUBLE_EQ(std::stod(cells[0]), 0.02 * rows);
    EXPECT_EQ(cells[15], "solved");
    ++rows;
  }
  EXPECT_EQ(rows, 25);
}

TEST(SimCsv, CellsMatchTheTickRecords) {
  Scenario s = reference_scenario();
  const SimulationResult r = short_run(s);
  std::ostringstream out;
  write_csv_log(out, r.log);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  const std::vector<std::string> row0 = split(line);
  EXPECT_EQ(std::stod(row0[1]), s.initial.state(0));  // x
  EXPECT_EQ(std::stod(row0[3]), s.initial.state(2));  // alpha
  EXPECT_EQ(std::stod(row0[7]), 300.0);               // applied thrust
  EXPECT_EQ(std::stod(row0[9]), s.initial.state(0));  // pred_x (prediction = measurement)
  EXPECT_EQ(row0[16], "2");                           // iterations
  EXPECT_EQ(row0[18], "");                            // cost not reported
  EXPECT_EQ(std::stod(row0[19]), 1e-7);               // kkt
  std::getline(in, line);
  const std::vector<std::string> row1 = split(line);
  EXPECT_EQ(row1[9], "");  // no prediction on odd ticks
  EXPECT_EQ(row1[19], "");
  // Doubles are written to round-trip exactly.
  EXPECT_EQ(std::stod(row1[2]), r.log[1].state(1));
}

TEST(SimCsv, RunDirectoryFiles) {
  Scenario s = reference_scenario();
  const SimulationResult r = short_run(s);
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "sim_csv_run_dir" / "nested";
  std::filesystem::remove_all(dir);
  // No interpreter: the figures are skipped with a warning, the data is still written.
  const PlotResult plots = write_run_outputs(dir.string(), s, r, PlotCommand{});
  EXPECT_FALSE(plots.written);
  EXPECT_NE(plots.warning.find("plots not written"), std::string::npos) << plots.warning;
  std::ifstream csv(dir / "log.csv");
  ASSERT_TRUE(csv);
  int lines = 0;
  std::string line;
  while (std::getline(csv, line)) {
    ++lines;
  }
  EXPECT_EQ(lines, 26);
  std::ifstream summary(dir / "summary.json");
  ASSERT_TRUE(summary);
  const nlohmann::json j = nlohmann::json::parse(summary);
  EXPECT_EQ(j["ticks"], 25);
  EXPECT_EQ(j["scenario_config"]["vehicle"]["mass"], 30.0);
  EXPECT_EQ(j["scenario_config"]["formulation"]["landing"]["horizon"], 100);
  std::filesystem::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace rocket::sim
