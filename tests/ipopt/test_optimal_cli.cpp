// `rocketsim optimal`: exit codes, the JSON fields of docs/cli.md, the readable summary and --out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/cli_run.hpp"

namespace {

using rocket::test::CliRun;

std::filesystem::path test_dir() { return std::filesystem::path(testing::TempDir()) / "rocketsim_optimal_test"; }

CliRun rocketsim(const std::string& args) { return rocket::test::run_cli(ROCKETSIM_PATH, args, test_dir()); }

std::string write_scenario(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(test_dir());
  const std::filesystem::path path = test_dir() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(OptimalCli, JsonHasTheContractFields) {
  const CliRun r = rocketsim("optimal --json --quiet --nodes 40");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // stdout is exactly one JSON object
  for (const char* key : {"fuel_impulse", "touchdown_t", "status", "thrust_max_used", "nodes", "iterations", "wall_s",
                          "bare", "touchdown", "momentum_bound"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"fuel_impulse", "touchdown_t", "status", "iterations", "wall_s", "thrust_max_used"}) {
    EXPECT_TRUE(j["bare"].contains(key)) << "bare." << key;
    EXPECT_TRUE(j["flight_rows"].contains(key)) << "flight_rows." << key;
  }
  EXPECT_TRUE(j["flight_rows"]["problem"]["glide_slope_rows"].get<bool>());
  EXPECT_TRUE(j["flight_rows"]["problem"]["lateral_speed_rows"].get<bool>());
  EXPECT_FALSE(j["problem"]["glide_slope_rows"].get<bool>());
  EXPECT_TRUE(j["problem"]["glide_slope"].is_null());
  EXPECT_EQ(j["nodes"], 40);
  EXPECT_DOUBLE_EQ(j["thrust_max_used"].get<double>(), 0.85 * 600.0);  // the reference vehicle's 600 N
  EXPECT_DOUBLE_EQ(j["bare"]["thrust_max_used"].get<double>(), 600.0);
  ASSERT_EQ(j["status"], "solved");
  ASSERT_EQ(j["bare"]["status"], "solved");
  EXPECT_GT(j["iterations"].get<int>(), 0);
  EXPECT_GT(j["wall_s"].get<double>(), 0.0);
  EXPECT_LE(j["bare"]["fuel_impulse"].get<double>(), j["fuel_impulse"].get<double>());
  EXPECT_GE(j["fuel_impulse"].get<double>(), j["momentum_bound"].get<double>());
  EXPECT_TRUE(j["touchdown"]["within_tolerances"].get<bool>());
}

TEST(OptimalCli, SummaryHasOneLinePerResult) {
  const CliRun r = rocketsim("optimal --quiet --nodes 40");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4U) << r.out;
  EXPECT_EQ(lines[0].rfind("scenario", 0), 0U) << lines[0];
  EXPECT_EQ(lines[1].rfind("optimal", 0), 0U) << lines[1];
  EXPECT_EQ(lines[2].rfind("bare", 0), 0U) << lines[2];
  EXPECT_NE(lines[1].find("fuel_impulse"), std::string::npos);
  EXPECT_NE(lines[2].find("status solved"), std::string::npos);
  EXPECT_EQ(lines[3].rfind("flight_rows", 0), 0U) << lines[3];
  EXPECT_NE(lines[3].find("glide slope, lateral speed"), std::string::npos) << lines[3];
}

TEST(OptimalCli, BadNodesExit2) {
  for (const char* nodes : {"0", "3", "2001", "abc", "1.5"}) {
    const CliRun r = rocketsim(std::string("optimal --json --nodes ") + nodes);
    EXPECT_EQ(r.exit_code, 2) << nodes;
    EXPECT_NE(r.err.find("rocketsim: error:"), std::string::npos) << nodes;
    const nlohmann::json j = nlohmann::json::parse(r.out);  // the error as the one JSON object
    EXPECT_EQ(j["exit_code"], 2) << nodes;
  }
}

TEST(OptimalCli, BadScenarioExit2) {
  const std::string unknown = write_scenario("optimal_unknown_key.toml", "[vehicle]\nmas = 3.0\n");
  EXPECT_EQ(rocketsim("optimal --quiet --scenario " + unknown).exit_code, 2);
  EXPECT_EQ(rocketsim("optimal --quiet --scenario " + (test_dir() / "missing.toml").string()).exit_code, 2);
  // valid as a scenario, but the vehicle already stands on the pad: no landing to optimise
  const std::string on_pad = write_scenario("optimal_on_pad.toml", "[initial]\nstate = [400.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n");
  const CliRun r = rocketsim("optimal --quiet --scenario " + on_pad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("initial.state"), std::string::npos) << r.err;
}

TEST(OptimalCli, NoSolutionIsAStatusNotANumber) {
  // 600 m in at most 5 s: even free fall takes 11 s, so neither problem has a feasible point.
  const std::string short_time = write_scenario("optimal_short.toml", "[touchdown]\nt_max = 5.0\n");
  const CliRun r = rocketsim("optimal --json --quiet --nodes 40 --scenario " + short_time);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const nlohmann::json* p : {&j, &j["bare"], &j["flight_rows"]}) {
    EXPECT_NE((*p)["status"], "solved");
    EXPECT_FALSE((*p)["solved"].get<bool>());
    EXPECT_TRUE((*p)["fuel_impulse"].is_null());
    EXPECT_TRUE((*p)["touchdown_t"].is_null());
  }
  EXPECT_EQ(rocketsim("optimal --quiet --require-solved --nodes 40 --scenario " + short_time).exit_code, 3);
  const CliRun text = rocketsim("optimal --quiet --nodes 40 --scenario " + short_time);
  EXPECT_NE(text.out.find("no solution"), std::string::npos) << text.out;
}

TEST(OptimalCli, OutWritesTheTrajectories) {
  const std::filesystem::path out = test_dir() / "optimal_out";
  std::filesystem::remove_all(out);
  const CliRun r = rocketsim("optimal --quiet --nodes 40 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"optimal.csv", "bare.csv", "flight_rows.csv"}) {
    std::ifstream in(out / name);
    ASSERT_TRUE(in) << name;
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "t,x,y,alpha,vx,vy,alpha_rate,thrust,nozzle");
    int rows = 0;
    std::string last;
    for (std::string line; std::getline(in, line); ++rows) last = line;
    EXPECT_EQ(rows, 41) << name;  // N + 1 nodes
    EXPECT_EQ(last.substr(last.size() - 2), ",,") << "no input at the last node: " << last;
  }
  std::ifstream summary(out / "summary.json");
  ASSERT_TRUE(summary);
  const nlohmann::json j = nlohmann::json::parse(summary);
  EXPECT_EQ(j["nodes"], 40);
}

}  // namespace
