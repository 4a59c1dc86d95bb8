// rocketsim bench: order statistics and histograms of the runner (bench_stats), the JSON fields of a short
// run, and bad options (exit 2 naming the option, docs/cli.md). No timing is asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/bench/bench_runner.hpp"
#include "host_sim/bench/bench_stats.hpp"
#include "tests/support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rocket::sim::bench;

using rocket::test::CliRun;

fs::path temp_dir() {
  const fs::path dir = fs::path(testing::TempDir()) / "rocketsim_bench_test";
  fs::create_directories(dir);
  return dir;
}

CliRun rocketsim(const std::string& args) { return rocket::test::run_cli(ROCKETSIM_PATH, args, temp_dir()); }

// The runner's schedule rule on chosen timestamps (period 20 ms, release at 1 s).
TEST(BenchSchedule, AMissIsAFinishAfterTheNextReleaseAndSkipsToTheNextGridPoint) {
  constexpr std::int64_t T = 20000000, t0 = 1000000000;
  const TickSchedule early = next_release(t0, t0 + T / 2, T);  // done within its period
  EXPECT_FALSE(early.miss);
  EXPECT_EQ(early.skipped, 0);
  EXPECT_EQ(early.next, t0 + T);
  const TickSchedule at = next_release(t0, t0 + T, T);  // done exactly at the next release: not late
  EXPECT_FALSE(at.miss);
  EXPECT_EQ(at.next, t0 + T);
  const TickSchedule just = next_release(t0, t0 + T + 1, T);  // 1 ns late: one period skipped
  EXPECT_TRUE(just.miss);
  EXPECT_EQ(just.skipped, 1);
  EXPECT_EQ(just.next, t0 + 2 * T);
  const TickSchedule far = next_release(t0, t0 + 5 * T / 2, T);  // 2.5 periods: releases t0 + T, + 2T skipped
  EXPECT_TRUE(far.miss);
  EXPECT_EQ(far.skipped, 2);
  EXPECT_EQ(far.next, t0 + 3 * T);
  EXPECT_GT(far.next, t0 + 5 * T / 2);  // the next release is never in the past
}

TEST(BenchStats, QuantileInterpolatesBetweenRanks) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 1.0), 100.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.5), 50.5);      // position 49.5
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.99), 99.01);    // position 98.01
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.999), 99.901);  // position 98.901
  EXPECT_DOUBLE_EQ(quantile_sorted({7.0}, 0.99), 7.0);
  EXPECT_TRUE(std::isnan(quantile_sorted({}, 0.5)));
}

TEST(BenchStats, SummaryOfAnUnsortedSample) {
  const Summary s = summarize({5.0, 1.0, 4.0, 2.0, 3.0});
  EXPECT_EQ(s.count, 5U);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.p99, 4.96);  // position 3.96 between 4 and 5
  EXPECT_DOUBLE_EQ(s.p999, 4.996);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  const Summary e = summarize({});
  EXPECT_EQ(e.count, 0U);
  EXPECT_TRUE(std::isnan(e.median));
  EXPECT_TRUE(std::isnan(e.max));
}

TEST(BenchStats, OneOutlierIsTheMaxNotTheP99) {
  std::vector<double> v(1000, 100.0);
  v[500] = 5000.0;
  const Summary s = summarize(v);
  EXPECT_DOUBLE_EQ(s.median, 100.0);
  EXPECT_DOUBLE_EQ(s.p99, 100.0);
  EXPECT_DOUBLE_EQ(s.max, 5000.0);
  EXPECT_NEAR(s.p999, 100.0 + 0.001 * 4900.0, 1e-9);  // position 998.001: 0.001 of the way to the outlier
}

TEST(BenchStats, DecadeEdges125) {
  EXPECT_EQ(decade_edges_125(3.0, 40.0), (std::vector<double>{2, 5, 10, 20, 50}));
  EXPECT_EQ(decade_edges_125(1.0, 1.0), (std::vector<double>{1, 2}));
  EXPECT_EQ(decade_edges_125(10.0, 99.0), (std::vector<double>{10, 20, 50, 100}));
  EXPECT_THROW(decade_edges_125(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(decade_edges_125(2.0, 1.0), std::invalid_argument);
}

TEST(BenchStats, HistogramBinsAreHalfOpen) {
  const Histogram h = histogram({0.5, 1.0, 1.5, 2.0, 4.99, 5.0, 10.0, 100.0, std::nan("")}, {1.0, 2.0, 5.0, 10.0});
  ASSERT_EQ(h.bins.size(), 3U);
  EXPECT_EQ(h.below, 1U);    // 0.5
  EXPECT_EQ(h.bins[0], 2U);  // 1.0, 1.5
  EXPECT_EQ(h.bins[1], 2U);  // 2.0, 4.99
  EXPECT_EQ(h.bins[2], 1U);  // 5.0
  EXPECT_EQ(h.above, 3U);    // 10.0 (the last edge is exclusive), 100, NaN
  EXPECT_EQ(h.total(), 9U);
  EXPECT_THROW(histogram({1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(histogram({1.0}, {2.0, 1.0}), std::invalid_argument);
}

TEST(BenchStats, TextHistogramShowsTheOccupiedRangeWithProportionalBars) {
  const Histogram h = histogram({1, 1, 1, 1, 3, 30}, {1, 2, 5, 10, 20, 50, 100});
  const std::string text = format_histogram(h, "us", 8);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5U) << text;  // bins [1,2) .. [20,50): first to last non-empty
  EXPECT_NE(lines[0].find("########"), std::string::npos) << text;  // the peak (4) is the full width
  EXPECT_EQ(lines[0].find("#########"), std::string::npos) << text;
  EXPECT_NE(lines[1].find(" ##"), std::string::npos) << text;  // 1 of 4: ceil(8 / 4) = 2
  EXPECT_EQ(lines[2].find('#'), std::string::npos) << text;    // empty bin inside the range, no bar
  EXPECT_NE(lines[4].find("50)"), std::string::npos) << text;
}

TEST(BenchOptions, RangesAreChecked) {
  BenchOptions o;
  EXPECT_NO_THROW(validate(o));
  const auto bad = [](auto change, const char* option) {
    BenchOptions b;
    change(b);
    try {
      validate(b);
      ADD_FAILURE() << option << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(option, 0), 0U) << e.what();
    }
  };
  bad([](BenchOptions& b) { b.rate_hz = 0.0; }, "--rate");
  bad([](BenchOptions& b) { b.rate_hz = 1000.5; }, "--rate");
  bad([](BenchOptions& b) { b.rate_hz = std::numeric_limits<double>::quiet_NaN(); }, "--rate");
  bad([](BenchOptions& b) { b.rate_hz = std::numeric_limits<double>::infinity(); }, "--rate");
  bad([](BenchOptions& b) { b.ticks = 0; }, "--ticks");
  bad([](BenchOptions& b) { b.priority = 100; }, "--priority");
  bad([](BenchOptions& b) { b.cpu = 4096; }, "--cpu");
  bad([](BenchOptions& b) { b.load = -1; }, "--load");
  BenchOptions top;
  top.rate_hz = 1000.0;
  EXPECT_NO_THROW(validate(top));
}

TEST(BenchCli, JsonHasTheContractFields) {
  const CliRun r = rocketsim("bench --ticks 20 --rate 200 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ticks"], 20);
  EXPECT_DOUBLE_EQ(j["rate_hz"].get<double>(), 200.0);
  for (const char* group : {"solve_us", "wake_latency_us", "feedback_us", "prepare_us"}) {
    ASSERT_TRUE(j.contains(group)) << group;
    for (const char* f : {"min", "median", "p99", "p99.9", "max"}) {
      ASSERT_TRUE(j[group][f].is_number()) << group << "." << f;
    }
    EXPECT_LE(j[group]["min"].get<double>(), j[group]["median"].get<double>()) << group;
    EXPECT_LE(j[group]["median"].get<double>(), j[group]["p99"].get<double>()) << group;
    EXPECT_LE(j[group]["p99"].get<double>(), j[group]["max"].get<double>()) << group;
  }
  EXPECT_GT(j["solve_us"]["min"].get<double>(), 0.0);
  ASSERT_TRUE(j["deadline_misses"].is_number_integer());
  ASSERT_TRUE(j["skipped_periods"].is_number_integer());
  // How many ticks miss their deadline on a shared machine is a figure, not a test; what the counts must
  // satisfy whatever the timing is (run_bench): a miss is a tick that ends after the next release,
  // t1 > deadline + period, so it skips (t1 - deadline) / period >= 1 grid periods, and nothing else skips.
  const long misses = j["deadline_misses"].get<long>();
  const long skipped = j["skipped_periods"].get<long>();
  EXPECT_GE(misses, 0);
  EXPECT_GE(skipped, misses);
  EXPECT_EQ(misses == 0, skipped == 0);
  long statuses = 0;
  for (const auto& [name, n] : j["status_counts"].items()) statuses += n.get<long>();
  EXPECT_EQ(statuses, 20);
  const nlohmann::json& c = j["conditions"];
  EXPECT_EQ(c["clock"], "CLOCK_MONOTONIC");
  EXPECT_TRUE(c["scheduler"].is_string());
  EXPECT_TRUE(c["mlockall"].is_boolean());
  EXPECT_GE(c["nproc"].get<long>(), 1);
  EXPECT_EQ(c["loadavg_start"].size(), 3U);
}

TEST(BenchCli, OutWritesTheTickCsv) {
  const fs::path dir = temp_dir() / "out";
  fs::remove_all(dir);
  const CliRun r = rocketsim("bench --ticks 5 --rate 500 --json --quiet --no-mlock --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream csv(dir / "bench.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "tick,flight,t,wake_latency_us,feedback_us,prepare_us,solve_us,work_us,miss,qp_iterations,status");
  // Each row's miss flag is its timestamps' verdict: work_us is (finish - release) and a miss is a finish
  // after the next release, work > period. Both are whole nanoseconds and the CSV prints microseconds to
  // three decimals, so a miss shows work_us >= period_us + 0.001: the cut at + 0.0005 is exact. The JSON's
  // count is the number of flagged rows.
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const double period_us = j["period_us"].get<double>();
  EXPECT_DOUBLE_EQ(period_us, 2000.0);  // 500 Hz
  int rows = 0;
  long flagged = 0;
  for (std::string l; std::getline(csv, l);) {
    ++rows;
    std::vector<std::string> fields;
    std::istringstream in(l);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    ASSERT_EQ(fields.size(), 11U) << l;
    const double work_us = std::stod(fields[7]);
    const bool miss = fields[8] == "1";
    EXPECT_TRUE(fields[8] == "0" || miss) << l;
    EXPECT_EQ(miss, work_us > period_us + 0.0005) << l;
    flagged += miss ? 1 : 0;
  }
  EXPECT_EQ(rows, 5);
  EXPECT_EQ(flagged, j["deadline_misses"].get<long>());
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

TEST(BenchCli, BadArgumentsExit2NamingTheOption) {
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {"bench --rate 0 --json", "--rate"},
           {"bench --rate 1001 --json", "--rate"},
           {"bench --rate nan --json", "--rate"},
           {"bench --rate -5 --json", "--rate"},
           {"bench --ticks 0 --json", "--ticks"},
           {"bench --ticks abc --json", "--ticks"},
           {"bench --priority 200 --json", "--priority"},
           {"bench --load -2 --json", "--load"}}) {
    const CliRun r = rocketsim(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": " << r.err;  // one line
    EXPECT_TRUE(nlohmann::json::parse(r.out).contains("error")) << args;
  }
}

}  // namespace
