// Fixed-tick deadline and jitter runner behind `rocketsim bench` (docs/cli.md, docs/performance.md).
//
// Each tick k has the absolute deadline t_k = t_0 + k T on CLOCK_MONOTONIC (T = 1 / rate). The runner sleeps
// with clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, t_k), records the wake-up latency (actual wake - t_k),
// hands the controller the measurement a real loop would have at that tick (the plant's state at the tick
// time), times the controller's step() and then, outside the timed path, advances the plant by one period
// under the command. A deadline miss is a tick whose work is not done by t_{k+1}; the schedule then skips to
// the first grid point after the end of the late tick (the skipped periods are counted). The landing scenario
// restarts when it touches down (or times out / diverges): the pre-flight initialization of the next flight
// is not a tick, and the schedule restarts one period after it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host_sim/bench/bench_stats.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim::bench {

// The schedule after one tick (pure: the runner's rule, tested on chosen timestamps). deadline: the tick's
// release t_k; finish: the end of its work; period: T [ns]. The work misses its deadline iff it ends after
// t_{k+1}; the next release is then the first grid point after the finish, skipping (finish - t_k) / T >= 1
// periods.
struct TickSchedule {
  bool miss = false;           // the work ended after the next release
  std::int64_t skipped = 0;    // grid periods skipped (0 without a miss)
  std::int64_t next = 0;       // [ns] the next tick's release
};
inline TickSchedule next_release(std::int64_t deadline, std::int64_t finish, std::int64_t period_ns) {
  TickSchedule s;
  s.next = deadline + period_ns;
  if (finish > s.next) {
    s.miss = true;
    s.skipped = (finish - deadline) / period_ns;  // >= 1
    s.next = deadline + (s.skipped + 1) * period_ns;
  }
  return s;
}

struct BenchOptions {
  long ticks = 3000;              // ticks to run (>= 1)
  double rate_hz = 50.0;          // tick rate [Hz], 0 < rate <= kMaxRateHz
  int priority = 0;               // SCHED_FIFO priority 1..99 to request; 0: keep the default scheduler
  bool lock_memory = true;        // mlockall(MCL_CURRENT | MCL_FUTURE) and a prefaulted stack, when permitted
  int cpu = -1;                   // pin the loop to this CPU (>= 0); -1: no pinning
  int load = 0;                   // busy child processes started for the run (killed at its end)
  bool keep_records = true;       // keep per-tick records (for the CSV)
  bool progress = true;           // progress lines on stderr
};

inline constexpr double kMaxRateHz = 1000.0;
inline constexpr std::size_t kPrefaultStackBytes = 512 * 1024;

// Checks the options; throws std::invalid_argument naming the option ("--rate: ...").
void validate(const BenchOptions& options);

// One tick.
struct TickRecord {
  std::int64_t tick = 0;            // 0-based tick index of the run
  std::int32_t flight = 0;          // 0-based flight (landing) index
  double t_flight = 0.0;            // [s] simulated time in the flight at this tick
  double wake_latency_us = 0.0;     // [us] actual wake-up - absolute deadline
  double feedback_us = 0.0;         // [us] measurement -> command (controller's own telemetry)
  double prepare_us = 0.0;          // [us] shift + prepare for the next tick
  double solve_us = 0.0;            // [us] whole step(), timed by the runner (CLOCK_MONOTONIC)
  double work_us = 0.0;             // [us] deadline -> end of step() (latency + solve)
  bool miss = false;                // work not done by the next tick's deadline
  int qp_iterations = 0;           // IPM iterations of the QP behind the command
  int tick_qp_iterations = 0;      // IPM iterations of the whole tick (the work budget's unit)
  const char* status = "";          // controller status name
};

// What the run obtained from the operating system.
struct RunConditions {
  std::string clock = "CLOCK_MONOTONIC";
  std::string sleep = "clock_nanosleep(TIMER_ABSTIME)";
  std::string scheduler = "SCHED_OTHER";  // what sched_getscheduler() reports during the run
  int priority = 0;                       // its priority
  std::string scheduler_note;             // why SCHED_FIFO was not obtained (empty when it was or not asked)
  bool mlockall_ok = false;
  std::string mlockall_note;              // strerror of a failed mlockall, or "not requested"
  std::size_t stack_prefault_bytes = 0;
  long timer_slack_ns = -1;               // prctl(PR_GET_TIMERSLACK) after asking for 1 ns (-1: not set)
  int cpu_requested = -1;
  bool pinned = false;
  std::string pin_note;
  int cpu_at_start = -1;                  // sched_getcpu() at the first and last tick
  int cpu_at_end = -1;
  int load_processes = 0;
  double loadavg_start[3] = {0, 0, 0};    // 1, 5, 15 min load averages at start and end
  double loadavg_end[3] = {0, 0, 0};
  long nproc = 0;
  std::string cpu_model;
  std::string kernel;
  std::string timer_resolution;           // clock_getres of CLOCK_MONOTONIC
};

struct BenchResult {
  long ticks = 0;
  double rate_hz = 0.0;
  double period_us = 0.0;
  double wall_s = 0.0;                    // [s] duration of the run
  Summary wake_latency_us;
  Summary solve_us;                       // whole step()
  Summary feedback_us;
  Summary prepare_us;
  Summary work_us;
  Summary qp_iterations;
  Summary tick_qp_iterations;  // IPM iterations of whole ticks (feedback and preparation)
  long deadline_misses = 0;
  long skipped_periods = 0;               // grid points skipped after misses
  int flights = 0;                        // flights started (restarts + 1)
  int touchdowns = 0;
  int init_failures = 0;                  // pre-flight initializations without a usable plan
  std::vector<std::pair<std::string, long>> status_counts;  // in order of first appearance
  RunConditions conditions;
  std::vector<TickRecord> records;        // when options.keep_records
};

// Runs the loop on the scenario. Throws std::invalid_argument for bad options, std::runtime_error for a
// failure of the operating system (fork, clock).
BenchResult run_bench(const Scenario& scenario, const BenchOptions& options);

// Writes records as CSV (header tick,flight,t,wake_latency_us,feedback_us,prepare_us,solve_us,work_us,miss,
// qp_iterations,status). Throws std::runtime_error when the file cannot be written.
void write_tick_csv(const std::string& path, const std::vector<TickRecord>& records);

}  // namespace rocket::sim::bench
