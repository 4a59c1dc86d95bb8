// Campaign files, the portable sampler and the rows (host_sim/montecarlo/).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "host_sim/common/portable_random.hpp"
#include "host_sim/montecarlo/campaign.hpp"
#include "host_sim/montecarlo/campaign_runner.hpp"
#include "host_sim/montecarlo/campaign_summary.hpp"
#include "host_sim/montecarlo/run_row.hpp"
#include "host_sim/montecarlo/sampler.hpp"
#include "host_sim/scenario/landing_envelope.hpp"
#include "host_sim/scenario/scenario_error.hpp"
#include "host_sim/scenario/scenario_loader.hpp"
#include "host_sim/scenario/scenario_toml.hpp"
#include "host_sim/sim/fault_schedule.hpp"

namespace rocket::sim::mc {
namespace {

TEST(PortableRandom, SplitMixMatchesTheReferenceOutput) {
  // First outputs of the reference splitmix64.c seeded with 0 (Vigna).
  SplitMix64 sm(0);
  EXPECT_EQ(sm.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(sm.next(), 0x6e789e6aa1b965f4ULL);
}

TEST(PortableRandom, StreamsDependOnSeedAndRunOnly) {
  Xoshiro256ss a = Xoshiro256ss::for_run(7, 3), b = Xoshiro256ss::for_run(7, 3);
  Xoshiro256ss c = Xoshiro256ss::for_run(7, 4), d = Xoshiro256ss::for_run(8, 3);
  int same_c = 0, same_d = 0;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    same_c += x == c.next() ? 1 : 0;
    same_d += x == d.next() ? 1 : 0;
  }
  EXPECT_EQ(same_c, 0);
  EXPECT_EQ(same_d, 0);
}

TEST(PortableRandom, DistributionsStayInRange) {
  Xoshiro256ss g(42);
  double sum = 0.0, sum2 = 0.0;
  std::set<std::int64_t> ints;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = g.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const std::int64_t k = g.uniform_int(-2, 2);
    ASSERT_GE(k, -2);
    ASSERT_LE(k, 2);
    ints.insert(k);
    const double z = g.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
  }
  EXPECT_EQ(ints.size(), 5U);
  // Mean and variance of n standard normals: standard errors 1/sqrt(n) = 0.007 and sqrt(2/n) = 0.01; 5 sigma.
  EXPECT_NEAR(sum / n, 0.0, 0.035);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
}

TEST(Campaign, BuiltinsLoad) {
  for (const std::string& name : builtin_campaign_names()) {
    const Campaign c = load_campaign(name);
    EXPECT_EQ(c.name, name);
    EXPECT_EQ(c.source, "built-in");
    const bool contract = name == "nominal" || name == "stretch" || name == "faults";
    EXPECT_EQ(c.runs, name == "nominal" || name == "stretch" ? 1000 : 200);
    // The landing envelope's touchdown time (docs/cli.md), 40 s for the dispersed flights, whose tolerances
    // are the dispersed ones.
    EXPECT_EQ(c.base.touchdown.t_max, contract ? 35.0 : 40.0) << name;
    if (!contract) {
      EXPECT_EQ(c.base.touchdown.vx, 0.2) << name;
      EXPECT_EQ(c.base.touchdown.alpha, 0.05) << name;
    }
    EXPECT_TRUE(c.base.estimator.enabled) << name;  // the flight configuration
  }
  EXPECT_EQ(builtin_campaign_names().size(), 7U);
  // Their start box: the contract's envelope (host_sim/scenario/landing_envelope.hpp), the stretch one for stretch.
  for (const std::string& name : builtin_campaign_names()) {
    const StartBox& box = name == "stretch" ? kStretchEnvelope : kLandingEnvelope;
    const Campaign c = load_campaign(name);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_EQ(c.initial.state[i].lo, box.low[i]) << name << " " << i;
      EXPECT_EQ(c.initial.state[i].hi, box.high[i]) << name << " " << i;
    }
  }
  EXPECT_EQ(load_campaign("stretch").initial.state[1].lo, 300.0);
  EXPECT_TRUE(load_campaign("dispersed").dispersion.plant_mass_scale.dispersed());
  EXPECT_FALSE(load_campaign("nominal").dispersion.plant_mass_scale.dispersed());
  // The base scenario carries every scenario section: fuel burn, faults.
  EXPECT_TRUE(burns_fuel(load_campaign("dispersed").base.plant));
  EXPECT_TRUE(burns_fuel(load_campaign("mass").base.plant));
  EXPECT_EQ(load_campaign("mass").base.estimator.isp, 200.0);
  EXPECT_GT(load_campaign("wind").base.disturbance.drag_area_normal, 0.0);
  EXPECT_TRUE(load_campaign("wind").dispersion.gust_speed_x.dispersed());
  EXPECT_FALSE(burns_fuel(load_campaign("nominal").base.plant));
  const FaultsConfig& f = load_campaign("faults").base.faults;
  EXPECT_EQ(f.qp_failure, Vec2(11.0, 11.3));
  EXPECT_EQ(f.clock_jump, -2.0);
  EXPECT_TRUE(no_faults(load_campaign("nominal").base.faults));
  EXPECT_FALSE(no_faults(f));
}

// The error names the key, and the line of the value.
void expect_error(const std::string& text, const std::string& key, int line) {
  try {
    (void)parse_campaign(text, "c.toml");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find("c.toml"), std::string::npos) << e.what();
  }
}

TEST(Campaign, BadKeysAndValuesAreNamed) {
  expect_error("name = \"a\"\nrunz = 3\n", "runz", 2);
  expect_error("name = \"a\"\nruns = 0\n", "runs", 2);
  expect_error("runs = 3\n", "name", 1);
  expect_error("name = \"a\"\n[dispersion]\nthrust_scale = [1.1, 0.9]\n", "dispersion.thrust_scale", 3);
  expect_error("name = \"a\"\n[dispersion]\nthrust_scale = [0.0, 1.0]\n", "dispersion.thrust_scale", 3);
  expect_error("name = \"a\"\n[dispersion]\ndelay_ticks = [0, 1.5]\n", "dispersion.delay_ticks[1]", 3);
  expect_error("name = \"a\"\n[dispersion]\nwind_x = [\"a\", 1]\n", "dispersion.wind_x[0]", 3);
  expect_error("name = \"a\"\n[initial]\nz = [0, 1]\n", "initial.z", 3);
  expect_error("name = \"a\"\n[scenario]\nvehicle.mas = 3\n", "vehicle.mas", 3);
  expect_error("name = \"a\"\n[dispersion]\nnoise_std = [1, 2]\n", "dispersion.noise_std", 3);
  expect_error("name = \"a\"\n[dispersion]\ndelay_ticks = [0, 1001]\n", "dispersion.delay_ticks", 3);
  // a box whose upright low corner (y = -1, alpha = 0) puts the body below the ground, while its all-low end
  // (y = -1, alpha = -1: tilted, lowest point 1.3 m up) and its all-high end do not
  try {
    (void)parse_campaign("name = \"a\"\n[initial]\ny = [-1.0, 50.0]\nalpha = [-1.0, 0.0]\n", "c.toml");
    ADD_FAILURE() << "a campaign with starts below the ground was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "initial.state") << e.what();
    EXPECT_NE(std::string(e.what()).find("below the ground"), std::string::npos) << e.what();
  }
}

Campaign tiny() { return load_campaign(ROCKET_TINY_CAMPAIGN); }

TEST(Sampler, RunsAreAFunctionOfSeedAndIndex) {
  const Campaign c = load_campaign("dispersed");
  for (const std::int64_t i : {0, 1, 64, 65, 500}) {
    const RunSpec a = sample_run(c, 11, i), b = sample_run(c, 11, i);
    EXPECT_TRUE(a.scenario == b.scenario) << i;
    EXPECT_FALSE(a.scenario == sample_run(c, 12, i).scenario) << i;
  }
}

TEST(Sampler, ReferenceThenCornersThenTheBox) {
  const Campaign c = load_campaign("nominal");
  const RunSpec r0 = sample_run(c, 1, 0);
  EXPECT_EQ(r0.start, StartKind::kReference);
  EXPECT_EQ(r0.scenario.initial.state, c.base.initial.state);
  std::set<std::vector<double>> corners;
  for (std::int64_t i = 1; i <= 64; ++i) {
    const RunSpec r = sample_run(c, 1, i);
    EXPECT_EQ(r.start, StartKind::kCorner);
    std::vector<double> v;
    for (int k = 0; k < kStateSize; ++k) {
      const Range& box = c.initial.state[static_cast<std::size_t>(k)];
      const double s = r.scenario.initial.state(k);
      EXPECT_TRUE(s == box.lo || s == box.hi);
      v.push_back(s);
    }
    corners.insert(v);
  }
  EXPECT_EQ(corners.size(), 64U);
  for (std::int64_t i = 65; i < 200; ++i) {
    const RunSpec r = sample_run(c, 1, i);
    EXPECT_EQ(r.start, StartKind::kRandom);
    for (int k = 0; k < kStateSize; ++k) {
      const Range& box = c.initial.state[static_cast<std::size_t>(k)];
      EXPECT_GE(r.scenario.initial.state(k), box.lo);
      EXPECT_LE(r.scenario.initial.state(k), box.hi);
    }
  }
}

TEST(Sampler, DispersionsStayInTheirRangesAndReachTheScenario) {
  const Campaign c = tiny();
  std::set<int> delays;
  for (std::int64_t i = 0; i < 300; ++i) {
    const RunSpec r = sample_run(c, 5, i);
    const RunDispersion& d = r.dispersion;
    EXPECT_GE(d.plant_mass, 0.9 * c.base.vehicle.mass);
    EXPECT_LE(d.plant_mass, 1.1 * c.base.vehicle.mass);
    EXPECT_GE(d.wind_x, -15.0);
    EXPECT_LE(d.wind_x, 15.0);
    delays.insert(d.delay_ticks);
    EXPECT_EQ(r.scenario.plant.mass, d.plant_mass);
    EXPECT_EQ(r.scenario.disturbance.wind_force(0), d.wind_x);
    EXPECT_EQ(r.scenario.disturbance.delay_ticks, d.delay_ticks);
    EXPECT_DOUBLE_EQ(r.scenario.disturbance.noise_std(0), d.noise_scale * 0.05);
    EXPECT_NO_THROW(validate(r.scenario));
  }
  EXPECT_EQ(delays, (std::set<int>{0, 1, 2}));
}

TEST(Sampler, LaterDispersionsReachTheScenarioAndLeaveTheEarlierDrawsAlone) {
  Campaign more = parse_campaign(R"(name = "more"
runs = 10
[scenario]
disturbance.drag_area_normal = 0.1
disturbance.thrust_lag = 0.02
[initial]
x = [0.0, 800.0]
y = [700.0, 1000.0]
[dispersion]
wind_speed_x = [-12.0, 12.0]
turbulence_std = [0.0, 2.0]
sensor_delay_ticks = [0, 3]
nozzle_lag = [0.0, 0.05]
gust_speed_x = [-7.0, 7.0]
)",
                                 "more.toml");
  // Without the new keys the defaults are the base's values.
  EXPECT_EQ(more.dispersion.thrust_lag.lo, 0.02);
  EXPECT_EQ(more.dispersion.thrust_lag.hi, 0.02);
  std::set<int> delays;
  for (std::int64_t i = 0; i < 200; ++i) {
    const RunSpec r = sample_run(more, 5, i);
    const RunDispersion& d = r.dispersion;
    EXPECT_GE(d.wind_speed_x, -12.0);
    EXPECT_LE(d.wind_speed_x, 12.0);
    EXPECT_EQ(r.scenario.disturbance.wind_speed(0), d.wind_speed_x);
    EXPECT_EQ(r.scenario.disturbance.turbulence_std, d.turbulence_std);
    EXPECT_EQ(r.scenario.disturbance.sensor_delay_ticks, d.sensor_delay_ticks);
    EXPECT_EQ(r.scenario.disturbance.thrust_lag, 0.02);
    EXPECT_EQ(r.scenario.disturbance.nozzle_lag, d.nozzle_lag);
    EXPECT_GE(d.gust_speed_x, -7.0);
    EXPECT_LE(d.gust_speed_x, 7.0);
    EXPECT_EQ(r.scenario.disturbance.gust_speed(0), d.gust_speed_x);
    delays.insert(d.sensor_delay_ticks);
    EXPECT_NO_THROW(validate(r.scenario));
  }
  EXPECT_EQ(delays, (std::set<int>{0, 1, 2, 3}));
  // The draws before the noise seed, and the seed itself, do not depend on the later dispersions.
  Campaign same = more;
  same.dispersion.wind_speed_x = Range{};
  same.dispersion.turbulence_std = Range{};
  same.dispersion.sensor_delay_ticks = Range{};
  same.dispersion.nozzle_lag = Range{};
  same.dispersion.gust_speed_x = Range{};
  for (std::int64_t i = 0; i < 20; ++i) {
    const RunSpec a = sample_run(more, 9, i);
    const RunSpec b = sample_run(same, 9, i);
    EXPECT_EQ(a.scenario.initial.state, b.scenario.initial.state);
    EXPECT_EQ(a.scenario.disturbance.seed, b.scenario.disturbance.seed);
    EXPECT_EQ(a.dispersion.plant_mass, b.dispersion.plant_mass);
  }
}

TEST(Sampler, ReplayedScenarioFileIsTheSameScenario) {
  const RunSpec r = sample_run(tiny(), 3, 5);
  const Scenario back = parse_scenario(scenario_to_toml(r.scenario), "replay.toml");
  EXPECT_TRUE(back == r.scenario);
}

TEST(Runner, RowsDoNotDependOnThreadsOrShards) {
  const Campaign c = tiny();
  RunnerOptions one;
  one.controller = "pd";
  one.jobs = 1;
  RunnerOptions two = one;
  two.jobs = 2;
  const std::vector<RunRow> a = run_campaign(c, 9, shard_runs(6, 0, 1), one);
  const std::vector<RunRow> b = run_campaign(c, 9, shard_runs(6, 0, 1), two);
  std::vector<RunRow> sharded = run_campaign(c, 9, shard_runs(6, 1, 2), two);
  const std::vector<RunRow> even = run_campaign(c, 9, shard_runs(6, 0, 2), one);
  sharded.insert(sharded.end(), even.begin(), even.end());
  std::sort(sharded.begin(), sharded.end(), [](const RunRow& x, const RunRow& y) { return x.run < y.run; });
  const auto csv = [](const std::vector<RunRow>& rows) {
    std::ostringstream out;
    for (const RunRow& r : rows) {
      write_csv_row(out, r);
    }
    return out.str();
  };
  ASSERT_EQ(a.size(), 6U);
  EXPECT_EQ(csv(a), csv(b));
  EXPECT_EQ(csv(a), csv(sharded));
  for (const RunRow& r : a) {
    EXPECT_EQ(r.outcome, "timeout");  // 2 s flights
    EXPECT_EQ(r.nonfinite_commands, 0);
    EXPECT_GT(r.fuel_impulse, 0.0);
    EXPECT_GT(r.ticks, 0);
  }
}

TEST(Rows, CsvRoundTripKeepsTheSummaryBitForBit) {
  const Campaign c = tiny();
  RunnerOptions o;
  o.controller = "pd";
  o.jobs = 2;
  const std::vector<RunRow> rows = run_campaign(c, 4, shard_runs(4, 0, 1), o);
  std::ostringstream out;
  out << csv_header() << '\n';
  for (const RunRow& r : rows) {
    write_csv_row(out, r);
  }
  std::istringstream in(out.str());
  const std::vector<RunRow> back = read_csv_rows(in, "rows.csv");
  CampaignIdentity id;
  id.campaign = "tiny";
  id.runs = 4;
  EXPECT_EQ(campaign_summary(id, rows).dump(), campaign_summary(id, back).dump());
  std::istringstream bad(csv_header() + "\n1,2,landed\n");
  EXPECT_THROW((void)read_csv_rows(bad, "rows.csv"), std::runtime_error);
}

TEST(Summary, CountsOutcomesAndListsFailures) {
  std::vector<RunRow> rows(3);
  rows[0].run = 0;
  rows[0].outcome = "landed";
  rows[0].touchdown = TouchdownReport{};
  rows[0].touchdown->vx = -0.05;
  rows[1].run = 1;
  rows[1].outcome = "hard_landing";
  rows[1].touchdown = TouchdownReport{};
  rows[1].touchdown->vx = 0.3;
  rows[1].detail = "|vx| = 0.3 m/s > 0.1";
  rows[2].run = 2;
  rows[2].outcome = "timeout";
  rows[2].nonfinite_commands = 2;
  CampaignIdentity id;
  id.seed = 5;
  const auto s = campaign_summary(id, rows);
  EXPECT_EQ(s["runs"], 3);
  EXPECT_EQ(s["landed"], 1);
  EXPECT_DOUBLE_EQ(s["success_rate"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(s["nonfinite_commands"], 2);
  EXPECT_EQ(s["touchdowns"], 2);
  EXPECT_DOUBLE_EQ(s["touchdown_abs_p99"]["vx"].get<double>(), 0.3);
  ASSERT_EQ(s["failures"].size(), 2U);
  EXPECT_EQ(s["failures"][0]["run"], 1);
  EXPECT_EQ(s["failures"][0]["cause"], "|vx| = 0.3 m/s > 0.1");
  EXPECT_EQ(s["failures"][1]["outcome"], "timeout");
}

}  // namespace
}  // namespace rocket::sim::mc
