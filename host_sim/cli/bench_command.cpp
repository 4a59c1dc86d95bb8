#include "host_sim/cli/bench_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "host_sim/bench/bench_stats.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/scenario/scenario_loader.hpp"
#include "host_sim/sim/run_plots.hpp"

#ifndef ROCKET_SOURCE_DIR
#define ROCKET_SOURCE_DIR "."
#endif

namespace rocket::sim::cli {

namespace {

using nlohmann::ordered_json;

ordered_json summary_json(const bench::Summary& s) {
  return ordered_json{{"min", s.min},   {"median", s.median}, {"p99", s.p99},
                      {"p99.9", s.p999}, {"max", s.max},       {"mean", s.mean}};
}

ordered_json histogram_json(const bench::Histogram& h) {
  ordered_json bins = ordered_json::array();
  if (h.below > 0) bins.push_back({{"lo", nullptr}, {"hi", h.edges.front()}, {"count", h.below}});
  for (std::size_t i = 0; i < h.bins.size(); ++i) {
    if (h.bins[i] > 0) bins.push_back({{"lo", h.edges[i]}, {"hi", h.edges[i + 1]}, {"count", h.bins[i]}});
  }
  if (h.above > 0) bins.push_back({{"lo", h.edges.back()}, {"hi", nullptr}, {"count", h.above}});
  return bins;
}

bench::Histogram histogram_of(const std::vector<bench::TickRecord>& recs, double bench::TickRecord::*field) {
  std::vector<double> v;
  v.reserve(recs.size());
  for (const auto& r : recs) v.push_back(r.*field);
  return bench::histogram(v, bench::decade_edges_125(1.0, 1e6));
}

ordered_json report_json(const bench::BenchResult& r, const bench::Histogram& solve_h,
                         const bench::Histogram& wake_h) {
  const bench::RunConditions& c = r.conditions;
  ordered_json status = ordered_json::object();
  for (const auto& [name, n] : r.status_counts) status[name] = n;
  ordered_json cond{
      {"clock", c.clock},
      {"sleep", c.sleep},
      {"scheduler", c.scheduler},
      {"priority", c.priority},
      {"scheduler_note", c.scheduler_note},
      {"mlockall", c.mlockall_ok},
      {"mlockall_note", c.mlockall_note},
      {"stack_prefault_bytes", c.stack_prefault_bytes},
      {"timer_slack_ns", c.timer_slack_ns},
      {"cpu_requested", c.cpu_requested},
      {"pinned", c.pinned},
      {"pin_note", c.pin_note},
      {"cpu_at_start", c.cpu_at_start},
      {"cpu_at_end", c.cpu_at_end},
      {"load_processes", c.load_processes},
      {"loadavg_start", {c.loadavg_start[0], c.loadavg_start[1], c.loadavg_start[2]}},
      {"loadavg_end", {c.loadavg_end[0], c.loadavg_end[1], c.loadavg_end[2]}},
      {"nproc", c.nproc},
      {"cpu_model", c.cpu_model},
      {"kernel", c.kernel},
      {"timer_resolution", c.timer_resolution}};
  return ordered_json{{"ticks", r.ticks},
                      {"rate_hz", r.rate_hz},
                      {"solve_us", summary_json(r.solve_us)},
                      {"wake_latency_us", summary_json(r.wake_latency_us)},
                      {"deadline_misses", r.deadline_misses},
                      {"feedback_us", summary_json(r.feedback_us)},
                      {"prepare_us", summary_json(r.prepare_us)},
                      {"work_us", summary_json(r.work_us)},
                      {"qp_iterations", summary_json(r.qp_iterations)},
                      {"tick_qp_iterations", summary_json(r.tick_qp_iterations)},
                      {"period_us", r.period_us},
                      {"skipped_periods", r.skipped_periods},
                      {"wall_s", r.wall_s},
                      {"flights", r.flights},
                      {"touchdowns", r.touchdowns},
                      {"init_failures", r.init_failures},
                      {"controller", "rti"},
                      {"status_counts", status},
                      {"solve_histogram_us", histogram_json(solve_h)},
                      {"wake_latency_histogram_us", histogram_json(wake_h)},
                      {"conditions", cond}};
}

std::string line(const char* name, const bench::Summary& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "  %-18s %10.1f %10.1f %10.1f %10.1f %10.1f\n", name, s.min, s.median, s.p99, s.p999,
                s.max);
  return buf;
}

void print_human(const bench::BenchResult& r, const bench::Histogram& solve_h, const bench::Histogram& wake_h) {
  const bench::RunConditions& c = r.conditions;
  std::cout << "rocketsim bench: " << r.ticks << " ticks at " << r.rate_hz << " Hz (" << r.flights << " flights, "
            << r.touchdowns << " touchdowns), " << r.wall_s << " s\n";
  std::cout << "  deadline misses: " << r.deadline_misses << " (skipped periods " << r.skipped_periods << ")\n";
  std::cout << "  [us]                      min     median        p99      p99.9        max\n";
  std::cout << line("wake latency", r.wake_latency_us) << line("solve (step)", r.solve_us)
            << line("  feedback", r.feedback_us) << line("  prepare", r.prepare_us)
            << line("work (dl->done)", r.work_us) << line("qp iterations", r.qp_iterations);
  std::cout << "  status:";
  for (const auto& [name, n] : r.status_counts) std::cout << " " << name << "=" << n;
  std::cout << "\n\nsolve time (whole step) histogram:\n" << bench::format_histogram(solve_h, "us");
  std::cout << "\nwake-up latency histogram:\n" << bench::format_histogram(wake_h, "us");
  std::printf(
      "\nconditions: %s, %s; scheduler %s prio %d%s%s; mlockall %s%s%s; stack prefault %zu B; timer slack %ld ns; "
      "cpu %s%s "
      "(ran on %d..%d); load processes %d; loadavg %.2f %.2f %.2f -> %.2f %.2f %.2f; nproc %ld; %s; %s; "
      "timer resolution %s\n",
      c.clock.c_str(), c.sleep.c_str(), c.scheduler.c_str(), c.priority, c.scheduler_note.empty() ? "" : ": ",
      c.scheduler_note.c_str(), c.mlockall_ok ? "ok" : "no", c.mlockall_note.empty() ? "" : ": ",
      c.mlockall_note.c_str(), c.stack_prefault_bytes, c.timer_slack_ns, c.pinned ? std::to_string(c.cpu_requested).c_str() : "not pinned",
      c.pinned ? "" : (" (" + c.pin_note + ")").c_str(), c.cpu_at_start, c.cpu_at_end, c.load_processes,
      c.loadavg_start[0], c.loadavg_start[1], c.loadavg_start[2], c.loadavg_end[0], c.loadavg_end[1],
      c.loadavg_end[2], c.nproc, c.cpu_model.c_str(), c.kernel.c_str(), c.timer_resolution.c_str());
  std::fflush(stdout);
}

}  // namespace

int run_bench_command(const BenchCommandOptions& options) {
  bench::BenchOptions run = options.run;
  run.progress = !options.quiet;
  try {
    bench::validate(run);
  } catch (const std::invalid_argument& e) {
    throw CommandError(kExitBadInput, e.what());
  }
  const Scenario scenario = options.scenario_file.empty() ? reference_scenario() : load_scenario(options.scenario_file);

  namespace fs = std::filesystem;
  if (!options.out_dir.empty()) {  // fail before the run, not after it
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    if (ec || !fs::is_directory(options.out_dir)) {
      throw CommandError(kExitRuntimeError, "--out: cannot create directory '" + options.out_dir + "'");
    }
  }
  if (!options.quiet) {
    std::fprintf(stderr, "bench: %ld ticks at %g Hz (%.1f s)%s\n", run.ticks, run.rate_hz,
                 static_cast<double>(run.ticks) / run.rate_hz,
                 run.load > 0 ? (", " + std::to_string(run.load) + " load processes").c_str() : "");
  }
  bench::BenchResult r;
  try {
    r = bench::run_bench(scenario, run);
  } catch (const std::invalid_argument& e) {
    throw CommandError(kExitBadInput, e.what());
  }
  const bench::Histogram solve_h = histogram_of(r.records, &bench::TickRecord::solve_us);
  const bench::Histogram wake_h = histogram_of(r.records, &bench::TickRecord::wake_latency_us);
  ordered_json report = report_json(r, solve_h, wake_h);

  if (!options.out_dir.empty()) {
    const std::string csv = options.out_dir + "/bench.csv";
    const std::string summary = options.out_dir + "/summary.json";
    try {
      bench::write_tick_csv(csv, r.records);
    } catch (const std::runtime_error& e) {
      throw CommandError(kExitRuntimeError, e.what());
    }
    {
      std::ofstream f(summary);
      f << report.dump(2) << "\n";
      if (!f) throw CommandError(kExitRuntimeError, summary + ": write failed");
    }
    PlotCommand cmd = default_plot_command();
    cmd.script = std::string(ROCKET_SOURCE_DIR) + "/scripts/plots/plot_bench.py";
    const PlotResult plots = write_run_plots(options.out_dir, cmd);
    ordered_json files = ordered_json::array({csv, summary});
    for (const std::string& f : plots.files) files.push_back(f);
    report["files"] = files;
    if (!plots.written) {
      report["plot_warning"] = plots.warning;
      std::cerr << "rocketsim: warning: " << plots.warning << std::endl;
    }
  }

  if (options.json) {
    std::cout << report.dump() << std::endl;
  } else {
    print_human(r, solve_h, wake_h);
    if (!options.out_dir.empty()) std::cout << "files: " << report["files"].dump() << std::endl;
  }
  return kExitOk;
}

}  // namespace rocket::sim::cli
