// The rocketsim program: --json output has the docs/cli.md fields; bad input exits non-zero with a one-line
// error naming the option, file or key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using rocket::test::CliRun;

fs::path temp_dir() {
  const fs::path dir = fs::path(testing::TempDir()) / "rocketsim_cli_test";
  fs::create_directories(dir);
  return dir;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliRun rocketsim(const std::string& args) { return rocket::test::run_cli(ROCKETSIM_PATH, args, temp_dir()); }

fs::path write_scenario(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p) << text;
  return p;
}

// One line ending in a newline.
bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

TEST(SimCli, SimulateJsonHasTheContractFields) {
  const CliRun r = rocketsim("simulate --controller pd --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["scenario"], "reference");
  EXPECT_EQ(j["controller"], "pd");
  EXPECT_EQ(j["plant"], "rk4");
  const std::string outcome = j["outcome"];
  EXPECT_TRUE(outcome == "landed" || outcome == "hard_landing" || outcome == "timeout" || outcome == "diverged");
  ASSERT_TRUE(j["touchdown"].is_object() || j["touchdown"].is_null());
  if (j["touchdown"].is_object()) {
    for (const char* k : {"t", "x", "vx", "vy", "alpha", "alpha_rate"}) {
      EXPECT_TRUE(j["touchdown"][k].is_number()) << k;
    }
  }
  EXPECT_TRUE(j["min_height"].is_number());
  EXPECT_TRUE(j["ticks"].is_number_integer());
  EXPECT_GT(j["ticks"].get<int>(), 0);
  EXPECT_TRUE(j["command_bounds_violated"].is_number_integer());
  EXPECT_TRUE(j["nonfinite_commands"].is_number_integer());
  for (const char* k : {"median", "p99", "max"}) {
    EXPECT_TRUE(j["solve_us"][k].is_number()) << k;
  }
  ASSERT_TRUE(j["status_counts"].is_object());
  EXPECT_EQ(j["status_counts"]["ok"], j["ticks"]);
}

TEST(SimCli, SimulateHumanSummaryAndTimeLimit) {
  const CliRun r = rocketsim("simulate --controller pd --t-max 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("outcome     timeout"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ticks       50"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("rocketsim simulate:"), std::string::npos);  // progress goes to stderr
}

TEST(SimCli, RequireLanded) {
  EXPECT_EQ(rocketsim("simulate --controller pd --t-max 1 --quiet --require-landed").exit_code, 3);
}

TEST(SimCli, ScenarioFileAndOutDirectory) {
  const fs::path scen = write_scenario("drop.toml",
                                       "name = \"drop\"\n[initial]\nstate = [400.0, 20.0, 0.0, 0.0, 0.0, 0.0]\n"
                                       "[touchdown]\nt_max = 2.0\n");
  const fs::path out = temp_dir() / "out_dir";
  fs::remove_all(out);
  const CliRun r =
      rocketsim("simulate --controller pd --json --quiet --scenario " + scen.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scenario"], "drop");
  EXPECT_EQ(j["scenario_file"], scen.string());
  const int ticks = j["ticks"];
  std::ifstream csv(out / "log.csv");
  ASSERT_TRUE(csv);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("t,x,y,alpha,vx,vy,alpha_rate,thrust,nozzle,pred_x,", 0), 0U) << line;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
  }
  EXPECT_EQ(rows, ticks);
  const nlohmann::json summary = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary["outcome"], j["outcome"]);
  EXPECT_EQ(summary["scenario_config"]["touchdown"]["t_max"], 2.0);
  // Figures: the PNGs, or (python / matplotlib missing) one warning line and the data above.
  EXPECT_TRUE(fs::exists(out / "trajectory.png") || r.err.find("warning: plots not written") != std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "plots.svg"));
}

TEST(SimCli, PrintScenario) {
  const fs::path scen = write_scenario("print.toml", "[vehicle]\nmass = 42.0\n");
  const CliRun r = rocketsim("simulate --print-scenario --t-max 12 --scenario " + scen.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vehicle"]["mass"], 42.0);
  EXPECT_EQ(j["plant"]["mass"], 42.0);
  EXPECT_EQ(j["simulation"]["t_max"], 12.0);
  EXPECT_EQ(j["initial"]["state"].size(), 6U);
  EXPECT_TRUE(j["formulation"]["landing"].contains("soft_l2"));
}

TEST(SimCli, BadOptionIsNamed) {
  const CliRun r = rocketsim("simulate --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(SimCli, BadChoicesAreNamed) {
  const CliRun c = rocketsim("simulate --controller fancy");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_TRUE(one_line(c.err)) << c.err;
  EXPECT_NE(c.err.find("--controller"), std::string::npos) << c.err;
  const CliRun p = rocketsim("simulate --plant ode45 --controller pd");
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("--plant"), std::string::npos) << p.err;
  const CliRun t = rocketsim("simulate --controller pd --t-max -1");
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("--t-max"), std::string::npos) << t.err;
  const CliRun big = rocketsim("simulate --controller pd --t-max 1e9");
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_NE(big.err.find("--t-max: simulation.t_max"), std::string::npos) << big.err;
}

TEST(SimCli, BadScenarioKeyIsNamed) {
  const fs::path scen = write_scenario("typo.toml", "[vehicle]\nmas = 3.0\n");
  const CliRun r = rocketsim("simulate --controller pd --json --scenario " + scen.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find(scen.string() + ":2:1: unknown key 'vehicle.mas'"), std::string::npos) << r.err;
  // With --json, stdout is still one JSON object.
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["exit_code"], 2);
  EXPECT_NE(j["error"].get<std::string>().find("vehicle.mas"), std::string::npos);

  const fs::path range = write_scenario("range.toml", "[vehicle]\nmass = -3\n");
  const CliRun q = rocketsim("simulate --controller pd --scenario " + range.string());
  EXPECT_EQ(q.exit_code, 2);
  EXPECT_NE(q.err.find("vehicle.mass must be > 0 (got -3)"), std::string::npos) << q.err;
}

TEST(SimCli, ImpossibleScenarioFailsWithoutOutputFiles) {
  for (const char* text : {"[initial]\nstate = [100.0, -50.0, 0.0, 0.0, 0.0, 0.0]\n", "[vehicle]\nmass = 80.0\n"}) {
    const fs::path scen = write_scenario("impossible.toml", text);
    const fs::path out = temp_dir() / "impossible_out";
    fs::remove_all(out);
    const CliRun r = rocketsim("simulate --controller pd --json --scenario " + scen.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find("impossible.toml:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << text;
  }
}

TEST(SimCli, MonteCarloCampaignErrorsAreOneLine) {
  const fs::path bad = write_scenario("bad_campaign.toml", "name = \"x\"\n[dispersion]\nthrust_scale = [1.2, 0.8]\n");
  const CliRun r = rocketsim("montecarlo --campaign " + bad.string() + " --runs 2 --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find("dispersion.thrust_scale"), std::string::npos) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out).contains("error"));
  const CliRun unknown = rocketsim("montecarlo --campaign nosuch --runs 2");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("nominal"), std::string::npos) << unknown.err;
  const CliRun replay = rocketsim("montecarlo --runs 2 --replay 1");
  EXPECT_EQ(replay.exit_code, 2);
  EXPECT_NE(replay.err.find("--replay"), std::string::npos) << replay.err;
}

TEST(SimCli, PrintCampaignGivesAFileThatLoadsAsTheSameCampaign) {
  const CliRun r = rocketsim("montecarlo --campaign stretch --print-campaign");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("name = \"stretch\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[initial]"), std::string::npos) << r.out;
  // The printed text, as a campaign file of one's own, flies: one run from it.
  const fs::path file = write_scenario("printed_stretch.toml", r.out);
  const CliRun run = rocketsim("montecarlo --campaign " + file.string() + " --runs 1 --json --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out).at("campaign"), "stretch");
}

TEST(SimCli, MissingScenarioFileIsNamed) {
  const CliRun r = rocketsim("simulate --controller pd --scenario /nonexistent/none.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/none.toml"), std::string::npos) << r.err;
}

TEST(SimCli, ChipmunkPlantKeepsStdoutToTheReport) {
  // Debian's Chipmunk prints a banner on stdout whenever a space is made: --json must still be one object.
  const CliRun r = rocketsim("simulate --controller pd --plant chipmunk --json --t-max 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("plant"), "chipmunk");
  EXPECT_EQ(r.out.find("Chipmunk"), std::string::npos);
}

TEST(SimCli, SubcommandOptionsAreChecked) {
  const CliRun runs = rocketsim("montecarlo --runs 0");
  EXPECT_EQ(runs.exit_code, 2);
  EXPECT_NE(runs.err.find("--runs"), std::string::npos) << runs.err;
  const CliRun shard = rocketsim("montecarlo --runs 4 --shard 3/2");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.err.find("--shard"), std::string::npos) << shard.err;
  const CliRun target = rocketsim("pil --target z80");
  EXPECT_EQ(target.exit_code, 2);
  EXPECT_NE(target.err.find("--target"), std::string::npos) << target.err;
  const CliRun none = rocketsim("");
  EXPECT_NE(none.exit_code, 0);
  EXPECT_TRUE(one_line(none.err)) << none.err;
}

TEST(SimCli, HelpAndVersion) {
  const CliRun help = rocketsim("simulate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--scenario"), std::string::npos);
  EXPECT_NE(help.out.find("pd"), std::string::npos);
  const CliRun version = rocketsim("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("rocketsim"), std::string::npos);
}

}  // namespace
