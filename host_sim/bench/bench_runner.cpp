#include "host_sim/bench/bench_runner.hpp"

#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

#include "host_sim/bench/bench_controller.hpp"
#include "host_sim/plant/plant_factory.hpp"
#include "host_sim/sim/fault_schedule.hpp"

namespace rocket::sim::bench {

namespace {

constexpr long kMaxTicks = 2000000;  // per-tick records are kept in memory (~80 bytes each)
constexpr int kMaxLoad = 64;

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + static_cast<std::int64_t>(ts.tv_nsec);
}

timespec to_timespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(ns % 1000000000LL);
  return ts;
}

// Sleeps until the absolute CLOCK_MONOTONIC time `deadline_ns` (returns at once when it has passed).
void sleep_until(std::int64_t deadline_ns) {
  const timespec ts = to_timespec(deadline_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// K busy child processes for the loaded run; always killed and reaped on destruction.
class LoadProcesses {
 public:
  explicit LoadProcesses(int count) {
    const pid_t parent = getpid();
    for (int i = 0; i < count; ++i) {
      const pid_t pid = fork();
      if (pid < 0) {
        const std::string why = std::strerror(errno);
        stop();
        throw std::runtime_error("--load: fork failed: " + why);
      }
      if (pid == 0) {
        // Child: dies with the parent, spins until killed (never returns into the parent's code).
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(0);
        volatile double x = 1.0;
        for (;;) x = x * 1.0000001 + 1e-9;
      }
      pids_.push_back(pid);
    }
  }
  ~LoadProcesses() { stop(); }
  LoadProcesses(const LoadProcesses&) = delete;
  LoadProcesses& operator=(const LoadProcesses&) = delete;

 private:
  void stop() {
    for (const pid_t pid : pids_) kill(pid, SIGKILL);
    for (const pid_t pid : pids_) {
      while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
    pids_.clear();
  }
  std::vector<pid_t> pids_;
};

// Scheduler, memory locking and affinity for the run, restored on destruction.
class RealTimeSetup {
 public:
  RealTimeSetup(const BenchOptions& o, RunConditions& c) {
    if (o.priority > 0) {
      old_policy_ = sched_getscheduler(0);
      sched_getparam(0, &old_param_);
      sched_param p{};
      p.sched_priority = o.priority;
      if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
        restore_sched_ = true;
      } else {
        c.scheduler_note = std::string("SCHED_FIFO ") + std::to_string(o.priority) + " not permitted (" +
                           std::strerror(errno) + "); running under the default scheduler";
      }
    } else {
      c.scheduler_note = "SCHED_FIFO not requested (--priority)";
    }
    const int pol = sched_getscheduler(0);
    c.scheduler = pol == SCHED_FIFO ? "SCHED_FIFO" : pol == SCHED_RR ? "SCHED_RR" : pol == SCHED_OTHER ? "SCHED_OTHER"
                                                                                                      : "other";
    sched_param now{};
    sched_getparam(0, &now);
    c.priority = now.sched_priority;

    if (o.lock_memory) {
      if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
        c.mlockall_ok = true;
        locked_ = true;
      } else {
        c.mlockall_note = std::string("mlockall failed: ") + std::strerror(errno);
      }
      prefault_stack();
      c.stack_prefault_bytes = kPrefaultStackBytes;
    } else {
      c.mlockall_note = "not requested (--no-mlock)";
    }

    // Timer slack (default 50 us for SCHED_OTHER) delays every absolute-time wake-up: ask for 1 ns.
    if (prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL) == 0) {
      c.timer_slack_ns = prctl(PR_GET_TIMERSLACK, 0UL, 0UL, 0UL, 0UL);
    }

    c.cpu_requested = o.cpu;
    if (o.cpu >= 0) {
      sched_getaffinity(0, sizeof old_mask_, &old_mask_);
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(static_cast<std::size_t>(o.cpu), &set);
      if (sched_setaffinity(0, sizeof set, &set) == 0) {
        c.pinned = true;
        restore_mask_ = true;
      } else {
        c.pin_note = std::string("sched_setaffinity(") + std::to_string(o.cpu) + ") failed: " + std::strerror(errno);
      }
    } else {
      c.pin_note = "not requested (--cpu)";
    }
  }
  ~RealTimeSetup() {
    if (restore_mask_) sched_setaffinity(0, sizeof old_mask_, &old_mask_);
    if (locked_) munlockall();
    if (restore_sched_) sched_setscheduler(0, old_policy_, &old_param_);
  }
  RealTimeSetup(const RealTimeSetup&) = delete;
  RealTimeSetup& operator=(const RealTimeSetup&) = delete;

 private:
  // Touches kPrefaultStackBytes of stack below this frame, so that the loop takes no stack page faults.
  static __attribute__((noinline)) void prefault_stack() {
    volatile unsigned char buf[kPrefaultStackBytes];
    for (std::size_t i = 0; i < sizeof buf; i += 1024) buf[i] = 0;
  }

  int old_policy_ = SCHED_OTHER;
  sched_param old_param_{};
  bool restore_sched_ = false;
  bool locked_ = false;
  cpu_set_t old_mask_{};
  bool restore_mask_ = false;
};

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

void fill_static_conditions(RunConditions& c) {
  c.nproc = sysconf(_SC_NPROCESSORS_ONLN);
  c.cpu_model = cpu_model();
  utsname u{};
  if (uname(&u) == 0) c.kernel = std::string(u.sysname) + " " + u.release;
  timespec res{};
  clock_getres(CLOCK_MONOTONIC, &res);
  c.timer_resolution = std::to_string(res.tv_nsec) + " ns";
  if (getloadavg(c.loadavg_start, 3) != 3) c.loadavg_start[0] = c.loadavg_start[1] = c.loadavg_start[2] = -1.0;
}

bool flight_over(const Scenario& s, const Plant& plant, double t_flight) {
  if (plant.touchdown().has_value()) return true;
  const double t_max = s.simulation.t_max > 0.0 ? s.simulation.t_max : s.touchdown.t_max;
  if (t_flight >= t_max) return true;
  const Vec6& x = plant.state();
  if (!x.allFinite()) return true;
  return std::fabs(x[0] - s.target.x) > s.simulation.max_distance || std::fabs(x[1]) > s.simulation.max_distance ||
         std::fabs(x[3]) > s.simulation.max_speed || std::fabs(x[4]) > s.simulation.max_speed ||
         std::fabs(x[5]) > s.simulation.max_alpha_rate;
}

}  // namespace

void validate(const BenchOptions& o) {
  if (o.ticks < 1 || o.ticks > kMaxTicks) {
    throw std::invalid_argument("--ticks: must be in 1.." + std::to_string(kMaxTicks) + " (got " +
                                std::to_string(o.ticks) + ")");
  }
  if (!std::isfinite(o.rate_hz) || !(o.rate_hz > 0.0) || o.rate_hz > kMaxRateHz) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", o.rate_hz);
    throw std::invalid_argument(std::string("--rate: must be a number in (0, 1000] Hz (got ") + buf + ")");
  }
  if (o.priority < 0 || o.priority > 99) {
    throw std::invalid_argument("--priority: must be in 1..99 (got " + std::to_string(o.priority) + ")");
  }
  const long ncpu = sysconf(_SC_NPROCESSORS_CONF);
  if (o.cpu < -1 || o.cpu >= ncpu || o.cpu >= CPU_SETSIZE) {
    throw std::invalid_argument("--cpu: must be in 0.." + std::to_string(ncpu - 1) + " (got " + std::to_string(o.cpu) +
                                ")");
  }
  if (o.load < 0 || o.load > kMaxLoad) {
    throw std::invalid_argument("--load: must be in 0.." + std::to_string(kMaxLoad) + " (got " +
                                std::to_string(o.load) + ")");
  }
}

BenchResult run_bench(const Scenario& scenario_in, const BenchOptions& o) {
  validate(o);
  Scenario scenario = scenario_in;
  scenario.simulation.rate_hz = o.rate_hz;
  const std::int64_t period_ns = std::llround(1e9 / o.rate_hz);
  const double period_s = static_cast<double>(period_ns) * 1e-9;

  BenchResult r;
  r.ticks = o.ticks;
  r.rate_hz = o.rate_hz;
  r.period_us = static_cast<double>(period_ns) * 1e-3;
  RunConditions& c = r.conditions;
  fill_static_conditions(c);
  c.load_processes = o.load;

  // Everything allocated before the loop: controller, plant, records.
  auto controller = std::make_unique<BenchController>(true);
  std::unique_ptr<Plant> plant = make_plant("rk4", scenario);
  r.records.reserve(static_cast<std::size_t>(o.ticks));

  // Load children first (they must not inherit the pinning, the priority or the locked memory).
  LoadProcesses load(o.load);
  RealTimeSetup rt(o, c);

  double t_flight = 0.0;
  MeasurementFaults measurement_faults(scenario.faults);
  const auto start_flight = [&]() {
    plant->reset(0.0, scenario.initial.state);
    if (!controller->reset(scenario, period_s)) ++r.init_failures;
    measurement_faults = MeasurementFaults(scenario.faults);
    t_flight = 0.0;
    ++r.flights;
  };
  start_flight();

  c.cpu_at_start = sched_getcpu();
  const std::int64_t t_run0 = now_ns();
  std::int64_t deadline = t_run0 + period_ns;
  std::int64_t next_progress = t_run0 + 10000000000LL;
  for (long k = 0; k < o.ticks; ++k) {
    sleep_until(deadline);
    const std::int64_t wake = now_ns();
    // The state at this tick (what the sensors deliver), through the scenario's measurement faults.
    const std::optional<Vec6> measurement = measurement_faults.apply(t_flight, plant->state());
    const std::int64_t t0 = now_ns();
    const BenchTick tick = controller->step(t_flight, measurement);
    const std::int64_t t1 = now_ns();

    TickRecord rec;
    rec.tick = k;
    rec.flight = r.flights - 1;
    rec.t_flight = t_flight;
    rec.wake_latency_us = static_cast<double>(wake - deadline) * 1e-3;
    rec.feedback_us = static_cast<double>(tick.feedback_ns) * 1e-3;
    rec.prepare_us = static_cast<double>(tick.prepare_ns) * 1e-3;
    rec.solve_us = static_cast<double>(t1 - t0) * 1e-3;
    rec.work_us = static_cast<double>(t1 - deadline) * 1e-3;
    rec.qp_iterations = tick.qp_iterations;
    rec.tick_qp_iterations = tick.tick_qp_iterations;
    rec.status = tick.status;
    const TickSchedule schedule = next_release(deadline, t1, period_ns);
    std::int64_t next = schedule.next;
    if (schedule.miss) {
      rec.miss = true;
      ++r.deadline_misses;
      r.skipped_periods += schedule.skipped;
    }
    r.records.push_back(rec);

    // Outside the timed path: the plant moves one period under the command.
    plant->advance(Vec2(tick.thrust, tick.nozzle), period_s);
    t_flight += period_s;
    if (flight_over(scenario, *plant, t_flight)) {
      if (plant->touchdown().has_value()) ++r.touchdowns;
      if (k + 1 < o.ticks) {
        start_flight();
        next = now_ns() + period_ns;  // the pre-flight initialization is not a tick
      }
    }
    if (o.progress && t1 >= next_progress) {
      std::fprintf(stderr, "bench: tick %ld/%ld, %ld deadline misses, flight %d\n", k + 1, o.ticks,
                   r.deadline_misses, r.flights);
      next_progress = t1 + 10000000000LL;
    }
    deadline = next;
  }
  r.wall_s = static_cast<double>(now_ns() - t_run0) * 1e-9;
  c.cpu_at_end = sched_getcpu();
  if (getloadavg(c.loadavg_end, 3) != 3) c.loadavg_end[0] = c.loadavg_end[1] = c.loadavg_end[2] = -1.0;

  std::vector<double> wake, solve, fb, prep, work, iters, tick_iters;
  for (std::vector<double>* v : {&wake, &solve, &fb, &prep, &work, &iters, &tick_iters}) v->reserve(r.records.size());
  std::map<std::string, long> counts;
  std::vector<std::string> order;
  for (const TickRecord& rec : r.records) {
    wake.push_back(rec.wake_latency_us);
    solve.push_back(rec.solve_us);
    fb.push_back(rec.feedback_us);
    prep.push_back(rec.prepare_us);
    work.push_back(rec.work_us);
    iters.push_back(static_cast<double>(rec.qp_iterations));
    tick_iters.push_back(static_cast<double>(rec.tick_qp_iterations));
    if (counts[rec.status]++ == 0) order.emplace_back(rec.status);
  }
  r.wake_latency_us = summarize(std::move(wake));
  r.solve_us = summarize(std::move(solve));
  r.feedback_us = summarize(std::move(fb));
  r.prepare_us = summarize(std::move(prep));
  r.work_us = summarize(std::move(work));
  r.qp_iterations = summarize(std::move(iters));
  r.tick_qp_iterations = summarize(std::move(tick_iters));
  for (const std::string& s : order) r.status_counts.emplace_back(s, counts[s]);
  return r;
}

void write_tick_csv(const std::string& path, const std::vector<TickRecord>& records) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  std::fprintf(f, "tick,flight,t,wake_latency_us,feedback_us,prepare_us,solve_us,work_us,miss,qp_iterations,status\n");
  for (const TickRecord& r : records) {
    std::fprintf(f, "%lld,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%d,%d,%s\n", static_cast<long long>(r.tick), r.flight,
                 r.t_flight, r.wake_latency_us, r.feedback_us, r.prepare_us, r.solve_us, r.work_us, r.miss ? 1 : 0,
                 r.qp_iterations, r.status);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(path + ": write failed");
}

}  // namespace rocket::sim::bench
