// `rocketsim verify --json` on a tiny sample set and `simulate --controller ipopt` for a few ticks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/cli_run.hpp"

namespace {

using rocket::test::CliRun;

CliRun rocketsim(const std::string& args) {
  return rocket::test::run_cli(ROCKETSIM_PATH, args, std::filesystem::path(testing::TempDir()) / "rocketsim_ipopt_test");
}

TEST(IpoptCli, VerifyJsonSmoke) {
  // The reference scenario cut to 4 s: the trajectory sample comes from a short flight, not a landing.
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "rocketsim_ipopt_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path scenario = dir / "verify_short.toml";
  std::ofstream(scenario) << "[simulation]\nt_max = 4.0\n";
  const CliRun r = rocketsim("verify --json --samples 2 --random 0 --scenario " + scenario.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // stdout is exactly one JSON object
  for (const char* key : {"samples", "agree", "max_du_rel", "max_cost_rel", "sqp_us_median", "ipopt_us_median",
                          "samples_detail"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["samples"], 2);
  ASSERT_EQ(j["samples_detail"].size(), 2U);
  EXPECT_EQ(j["samples_detail"][0]["kind"], "trajectory");
  EXPECT_EQ(j["samples_detail"][1]["kind"], "corner");
  for (const auto& s : j["samples_detail"]) {
    EXPECT_TRUE(s["sqp"].contains("status"));
    EXPECT_TRUE(s["ipopt"].contains("iterations"));
    EXPECT_GT(s["ipopt"]["us"].get<double>(), 0.0);
  }
  EXPECT_GE(j["agree"].get<int>(), 0);
  // The figures for a non-convex NLP (docs/cli.md): counts, each sample's flags behind them.
  for (const char* key : {"cross_certified", "no_worse", "same_minimum", "same_minimum_agree"}) {
    ASSERT_TRUE(j.contains(key) && j[key].is_number_integer()) << key;
  }
  const int n = j["samples"].get<int>();
  EXPECT_LE(j["same_minimum_agree"].get<int>(), j["same_minimum"].get<int>());
  EXPECT_LE(j["same_minimum"].get<int>(), n);
  EXPECT_LE(j["cross_certified"].get<int>(), n);
  EXPECT_LE(j["no_worse"].get<int>(), j["sqp_converged"].get<int>());
  int certified = 0, no_worse = 0, same = 0, same_agree = 0;
  for (const auto& s : j["samples_detail"]) {
    const auto& c = s["certified"];
    EXPECT_TRUE(c["sqp_by_ipopt"]["error"].is_number()) << s["label"];
    EXPECT_EQ(c["ipopt_by_sqp"]["kkt"], s["cross"]["start_kkt"]);
    EXPECT_EQ(c["both"].get<bool>(),
              c["sqp_by_ipopt"]["passed"].get<bool>() && c["ipopt_by_sqp"]["passed"].get<bool>());
    certified += c["both"].get<bool>() ? 1 : 0;
    no_worse += s["no_worse"].get<bool>() ? 1 : 0;
    same += s["same_minimum"].get<bool>() ? 1 : 0;
    same_agree += (s["same_minimum"].get<bool>() && s["agree"].get<bool>()) ? 1 : 0;
    if (s["same_minimum"].get<bool>()) {
      EXPECT_TRUE(s["active_set"]["same"].get<bool>()) << s["label"];
      EXPECT_LE(s["du_rel"].get<double>(), j["tolerances"]["same_minimum_du_rel"].get<double>()) << s["label"];
    }
  }
  EXPECT_EQ(j["cross_certified"], certified);
  EXPECT_EQ(j["no_worse"], no_worse);
  EXPECT_EQ(j["same_minimum"], same);
  EXPECT_EQ(j["same_minimum_agree"], same_agree);
  // At the trajectory sample (t = 1 s) Ipopt's solution passes the SQP's test: the same NLP.
  EXPECT_TRUE(j["samples_detail"][0]["certified"]["ipopt_by_sqp"]["passed"].get<bool>())
      << j["samples_detail"][0]["certified"].dump();
  // The SQP ran to --sqp-tol's default and the samples are certified at the flight tolerance.
  EXPECT_EQ(j["tolerances"]["sqp_kkt"].get<double>(), 1e-12);
  EXPECT_EQ(j["tolerances"]["certify"].get<double>(), 1e-8);
  for (const auto& s : j["samples_detail"]) {
    EXPECT_LE(s["sqp"]["kkt"].get<double>(), 1e-12) << s["label"];
  }
}

TEST(IpoptCli, VerifyRejectsBadNumbers) {
  for (const char* args : {"--sqp-tol -1", "--sqp-tol 1", "--sqp-tol nan", "--sqp-tol abc", "--every nan",
                           "--every inf", "--lead nan", "--lead -1"}) {
    const CliRun r = rocketsim(std::string("verify --json --samples 1 --random 0 ") + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
  }
}

TEST(IpoptCli, SimulateWithIpoptController) {
  const CliRun r = rocketsim("simulate --controller ipopt --t-max 0.2 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["controller"], "ipopt");
  EXPECT_GE(j["ticks"].get<int>(), 10);
  EXPECT_EQ(j["nonfinite_commands"], 0);
  EXPECT_EQ(j["status_counts"]["solved"], j["ticks"]);
}

}  // namespace
