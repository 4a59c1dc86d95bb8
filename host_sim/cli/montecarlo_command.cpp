// rocketsim montecarlo and montecarlo merge.
#include "host_sim/cli/montecarlo_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/human_summary.hpp"
#include "host_sim/common/format.hpp"
#include "host_sim/controllers/registry.hpp"
#include "host_sim/montecarlo/campaign.hpp"
#include "host_sim/montecarlo/campaign_runner.hpp"
#include "host_sim/montecarlo/campaign_summary.hpp"
#include "host_sim/montecarlo/fingerprint.hpp"
#include "host_sim/montecarlo/sampler.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/scenario/scenario_toml.hpp"
#include "host_sim/sim/run_output.hpp"
#include "host_sim/sim/run_plots.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rocket::sim::cli {
namespace {

namespace fs = std::filesystem;
using mc::RunRow;

// "I/K" (validated by the option parser).
std::pair<std::int64_t, std::int64_t> parse_shard(const std::string& s) {
  if (s.empty()) {
    return {0, 1};
  }
  const auto slash = s.find('/');
  return {std::stoll(s.substr(0, slash)), std::stoll(s.substr(slash + 1))};
}

std::string duration_text(double s) {
  if (!(s >= 0.0) || s > 1e7) {
    return "?";
  }
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  }
  return buf;
}

// The progress line on stderr: rewritten in place on a terminal, a line every 10 s otherwise.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const mc::Progress& p) {
    if (!enabled_) {
      return;
    }
    const bool final = p.done == p.total;
    if (!final && p.elapsed_s - last_ < (tty_ ? 0.5 : 10.0)) {
      return;
    }
    last_ = p.elapsed_s;
    const double rate = p.elapsed_s > 0.0 ? static_cast<double>(p.done) / p.elapsed_s : 0.0;
    const double left = rate > 0.0 ? static_cast<double>(p.total - p.done) / rate : -1.0;
    std::fprintf(stderr, "%smontecarlo: %lld/%lld runs, %lld landed, %.2f runs/s, %s left%s", tty_ ? "\r" : "",
                 static_cast<long long>(p.done), static_cast<long long>(p.total), static_cast<long long>(p.landed), rate,
                 final ? "0m00s" : duration_text(left).c_str(), tty_ && !final ? "   " : "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  bool tty_;
  double last_ = -1e9;
};

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    throw CommandError(kExitRuntimeError, "--out: cannot write " + path.string());
  }
}

void make_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw CommandError(kExitRuntimeError, "--out: cannot create directory " + dir);
  }
}

std::string rows_csv(const std::vector<RunRow>& rows) {
  std::ostringstream out;
  out << mc::csv_header() << '\n';
  for (const RunRow& r : rows) {
    mc::write_csv_row(out, r);
  }
  return out.str();
}

std::string timing_csv(const std::vector<RunRow>& rows) {
  std::ostringstream out;
  out << "run,wall_s,worst_tick_us\n";
  for (const RunRow& r : rows) {
    out << r.run << ',' << format_double(r.wall_s) << ',' << format_double(r.worst_tick_us) << '\n';
  }
  return out.str();
}

PlotCommand campaign_plot_command() {
  PlotCommand c = default_plot_command();
  if (!c.script.empty()) {
    c.script = (fs::path(c.script).parent_path() / "plot_campaign.py").string();
  }
  return c;
}

// rows.csv, summary.json and the figures of a whole campaign.
void write_campaign_outputs(const std::string& dir, const nlohmann::ordered_json& summary,
                            const std::vector<RunRow>& rows, bool quiet) {
  write_text(fs::path(dir) / "rows.csv", rows_csv(rows));
  write_text(fs::path(dir) / "summary.json", summary.dump(2) + "\n");
  const PlotResult plots = write_run_plots(dir, campaign_plot_command());
  if (!plots.written) {
    std::cerr << "rocketsim montecarlo: warning: " << plots.warning << "\n";
  } else if (!quiet) {
    std::cerr << "rocketsim montecarlo: wrote " << dir << "/{rows.csv,summary.json";
    for (const std::string& f : plots.files) {
      std::cerr << ',' << fs::path(f).filename().string();
    }
    std::cerr << "}\n";
  }
}

void print_summary(const nlohmann::ordered_json& s, bool json) {
  if (json) {
    std::cout << s.dump(2) << std::endl;
    return;
  }
  std::cout << "campaign " << s["campaign"].get<std::string>() << ", seed " << s["seed"].get<std::uint64_t>() << ": "
            << s["landed"].get<std::int64_t>() << " of " << s["runs"].get<std::int64_t>() << " landed ("
            << format_short(100.0 * s["success_rate"].get<double>(), 4) << " %)\n";
  std::cout << "outcomes:";
  for (const auto& [k, v] : s["outcomes"].items()) {
    std::cout << ' ' << k << ' ' << v.get<std::int64_t>();
  }
  std::cout << "\nnon-finite commands " << s["nonfinite_commands"].get<std::int64_t>()
            << ", out-of-bound commands " << s["command_bounds_violated"].get<std::int64_t>() << "\n";
  const auto& p = s["touchdown_abs_p99"];
  std::cout << "touchdown p99: |x_err| " << format_short(p["x_err"].get<double>()) << " m, |vx| "
            << format_short(p["vx"].get<double>()) << " m/s, |vy| " << format_short(p["vy"].get<double>())
            << " m/s, |alpha| " << format_short(p["alpha"].get<double>()) << " rad\n";
  for (const auto& f : s["failures"]) {
    std::cout << "failed: run " << f["run"].get<std::int64_t>() << " (seed " << f["seed"].get<std::uint64_t>()
              << "): " << f["outcome"].get<std::string>() << ": " << f["cause"].get<std::string>() << "\n";
  }
}

int replay(const MonteCarloOptions& opt, const mc::Campaign& campaign) {
  if (opt.out_dir.empty()) {
    throw CommandError(kExitBadInput, "--replay: needs --out DIR");
  }
  const mc::RunSpec spec = mc::sample_run(campaign, opt.seed, *opt.replay);
  make_dir(opt.out_dir);
  write_text(fs::path(opt.out_dir) / "scenario.toml",
             "# run " + std::to_string(*opt.replay) + " of campaign '" + campaign.name + "', seed " +
                 std::to_string(opt.seed) + " (" + mc::to_string(spec.start) + " start)\n" +
                 scenario_to_toml(spec.scenario));
  std::unique_ptr<Plant> plant = make_plant(opt.plant, spec.scenario);
  std::unique_ptr<Controller> controller = make_controller(opt.controller, spec.scenario);
  SimulationOptions sim;
  sim.controller_name = opt.controller;
  sim.plant_name = opt.plant;
  sim.scenario_file = (fs::path(opt.out_dir) / "scenario.toml").string();
  const SimulationResult result = simulate(spec.scenario, *controller, *plant, sim);
  const PlotResult plots = write_run_outputs(opt.out_dir, spec.scenario, result);
  if (!plots.written) {
    std::cerr << "rocketsim montecarlo: warning: " << plots.warning << "\n";
  }
  if (opt.json) {
    nlohmann::ordered_json j = to_json(result.report);
    j["run"] = *opt.replay;
    j["seed"] = opt.seed;
    std::cout << j.dump(2) << std::endl;
  } else {
    print_human_summary(std::cout, result.report);
  }
  return kExitOk;
}

}  // namespace

int run_montecarlo(const MonteCarloOptions& opt) {
  const mc::Campaign campaign = mc::load_campaign(opt.campaign);
  if (opt.print_campaign) {
    std::cout << campaign.text;
    return kExitOk;
  }
  // Unknown or unavailable controller / plant: fail before any run starts.
  (void)make_plant(opt.plant, campaign.base);
  (void)make_controller(opt.controller, campaign.base);
  if (opt.replay) {
    return replay(opt, campaign);
  }
  const std::int64_t runs = opt.runs.value_or(campaign.runs);
  const auto [shard, shard_count] = parse_shard(opt.shard);
  const int jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  if (!opt.out_dir.empty()) {
    make_dir(opt.out_dir);
  }
  mc::CampaignIdentity id;
  id.campaign = campaign.name;
  id.campaign_source = campaign.source == "built-in" ? "built-in" : opt.campaign;
  id.campaign_hash = mc::fnv1a64_hex(campaign.text);
  id.fingerprint = mc::binary_fingerprint();
  id.seed = opt.seed;
  id.runs = runs;
  id.controller = opt.controller;
  id.plant = opt.plant;

  if (!opt.quiet) {
    std::cerr << "rocketsim montecarlo: campaign '" << campaign.name << "' (" << id.campaign_source << "), " << runs
              << " runs, seed " << opt.seed << ", shard " << shard << "/" << shard_count << ", " << jobs
              << " jobs, controller " << opt.controller << ", plant " << opt.plant << "\n";
  }
  mc::RunnerOptions ro;
  ro.controller = opt.controller;
  ro.plant = opt.plant;
  ro.jobs = jobs;
  ro.shard = shard;
  ro.shard_count = shard_count;
  ProgressBar bar(!opt.quiet);
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<RunRow> rows =
      mc::run_campaign(campaign, opt.seed, mc::shard_runs(runs, shard, shard_count), ro, std::ref(bar));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::ordered_json summary = mc::campaign_summary(id, rows);
  if (shard_count > 1) {
    summary["shard"] = opt.shard;  // the summary of this shard's runs only
  }
  if (!opt.out_dir.empty()) {
    nlohmann::ordered_json shard_json = mc::identity_to_json(id);
    shard_json["shard_index"] = shard;
    shard_json["shard_count"] = shard_count;
    shard_json["rows"] = static_cast<std::int64_t>(rows.size());
    write_text(fs::path(opt.out_dir) / "shard.json", shard_json.dump(2) + "\n");
    write_text(fs::path(opt.out_dir) / "timing.csv", timing_csv(rows));
    const nlohmann::ordered_json timing = {{"wall_s", wall},
                                           {"runs", static_cast<std::int64_t>(rows.size())},
                                           {"jobs", jobs},
                                           {"flights_per_s", wall > 0.0 ? static_cast<double>(rows.size()) / wall : 0.0}};
    write_text(fs::path(opt.out_dir) / "timing.json", timing.dump(2) + "\n");
    if (shard_count > 1) {
      write_text(fs::path(opt.out_dir) / "rows.csv", rows_csv(rows));
    } else {
      write_campaign_outputs(opt.out_dir, summary, rows, opt.quiet);
    }
  }
  print_summary(summary, opt.json);
  return kExitOk;
}

int run_montecarlo_merge(const MergeOptions& opt) {
  if (opt.dirs.empty()) {
    throw CommandError(kExitBadInput, "merge: no shard directories given");
  }
  std::optional<mc::CampaignIdentity> id;
  std::int64_t shard_count = 0;
  std::set<std::int64_t> shards;
  std::vector<RunRow> rows;
  for (const std::string& dir : opt.dirs) {
    const fs::path shard_file = fs::path(dir) / "shard.json";
    std::ifstream in(shard_file);
    if (!in) {
      throw CommandError(kExitBadInput, "merge: " + shard_file.string() + ": cannot read");
    }
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw CommandError(kExitBadInput, "merge: " + shard_file.string() + ": " + e.what());
    }
    mc::CampaignIdentity this_id;
    std::int64_t index = 0, count = 0;
    try {
      this_id = mc::identity_from_json(j);
      index = j.at("shard_index").get<std::int64_t>();
      count = j.at("shard_count").get<std::int64_t>();
    } catch (const std::exception& e) {
      throw CommandError(kExitBadInput, "merge: " + shard_file.string() + ": " + e.what());
    }
    const nlohmann::ordered_json a = id ? mc::identity_to_json(*id) : nlohmann::ordered_json();
    const nlohmann::ordered_json b = mc::identity_to_json(this_id);
    if (id && a != b) {
      std::string what;
      for (const auto& [k, v] : b.items()) {
        if (a[k] != v) {
          what += (what.empty() ? "" : ", ") + k + " " + a[k].dump() + " vs " + v.dump();
        }
      }
      throw CommandError(kExitBadInput, "merge: " + dir + " is from another campaign run (" + what + ")");
    }
    if (id && count != shard_count) {
      throw CommandError(kExitBadInput, "merge: " + dir + ": shard count " + std::to_string(count) + ", the others " +
                                            std::to_string(shard_count));
    }
    if (!shards.insert(index).second) {
      throw CommandError(kExitBadInput, "merge: shard " + std::to_string(index) + " given twice (" + dir + ")");
    }
    id = this_id;
    shard_count = count;
    std::ifstream rin(fs::path(dir) / "rows.csv");
    if (!rin) {
      throw CommandError(kExitBadInput, "merge: " + dir + "/rows.csv: cannot read");
    }
    try {
      std::vector<RunRow> part = mc::read_csv_rows(rin, dir + "/rows.csv");
      rows.insert(rows.end(), part.begin(), part.end());
    } catch (const std::runtime_error& e) {
      throw CommandError(kExitBadInput, std::string("merge: ") + e.what());
    }
  }
  if (static_cast<std::int64_t>(shards.size()) != shard_count) {
    throw CommandError(kExitBadInput, "merge: " + std::to_string(shards.size()) + " of " + std::to_string(shard_count) +
                                          " shards given");
  }
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) { return a.run < b.run; });
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].run != static_cast<std::int64_t>(i)) {
      throw CommandError(kExitBadInput, "merge: run " + std::to_string(i) + " missing or repeated in the shards");
    }
  }
  if (static_cast<std::int64_t>(rows.size()) != id->runs) {
    throw CommandError(kExitBadInput, "merge: " + std::to_string(rows.size()) + " rows, the campaign has " +
                                          std::to_string(id->runs) + " runs");
  }
  const nlohmann::ordered_json summary = mc::campaign_summary(*id, rows);
  make_dir(opt.out_dir);
  nlohmann::ordered_json shard_json = mc::identity_to_json(*id);
  shard_json["shard_index"] = 0;
  shard_json["shard_count"] = 1;
  shard_json["rows"] = static_cast<std::int64_t>(rows.size());
  write_text(fs::path(opt.out_dir) / "shard.json", shard_json.dump(2) + "\n");
  write_campaign_outputs(opt.out_dir, summary, rows, opt.quiet);
  print_summary(summary, opt.json);
  return kExitOk;
}

}  // namespace rocket::sim::cli
