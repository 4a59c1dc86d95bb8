// Summary of one closed-loop run: everything the `simulate` JSON of docs/cli.md needs, plus extras.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/common/types.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/outcome.hpp"

namespace rocket::sim {

// Order statistics of a sample (all zero when empty).
struct SampleStats {
  std::int64_t count = 0;
  double median = 0.0;  // mean of the two middle values for an even count
  double p99 = 0.0;     // nearest rank: the ceil(0.99 n)-th smallest value
  double max = 0.0;
  double min = 0.0;
  double mean = 0.0;
};
SampleStats compute_stats(std::vector<double> samples);

// State at first ground contact (absolute x; x_err = x - target.x).
struct TouchdownReport {
  double t = 0.0;           // [s]
  double x = 0.0;           // [m]
  double y = 0.0;           // [m]
  double alpha = 0.0;       // [rad]
  double vx = 0.0;          // [m/s]
  double vy = 0.0;          // [m/s]
  double alpha_rate = 0.0;  // [rad/s]
  double x_err = 0.0;       // [m] signed, x - target.x
};

// The navigation filter over one run (docs/estimation.md).
struct EstimatorReport {
  Vec3 disturbance = Vec3::Zero();  // [m/s^2, m/s^2, rad/s^2] final estimate
  double mass = 0.0;                // [kg] final mass estimate
  double plant_mass = 0.0;          // [kg] the plant's mass at the end, for comparison
  std::int64_t corrections = 0;     // ticks whose measurement corrected the filter
  int nis_dof = 0;                  // degrees of freedom of one NIS sample (measurement rows)
  double nis_mean = 0.0;            // mean NIS over the corrections
  double nis_bound_lo = 0.0;        // two-sided 95 % chi-square interval of that mean for a consistent filter
  double nis_bound_hi = 0.0;
  std::int64_t mass_excited_ticks = 0;  // ticks the mass was observable
  Vec6 prediction_error_rms = Vec6::Zero();  // rms |estimate of the next state - true next state| per component
};

// 95 % two-sided bounds of the mean of `samples` NIS values with `dof` degrees of freedom each (a consistent
// filter's mean lies inside with probability 0.95); Wilson-Hilferty approximation of the chi-square quantiles.
void nis_bounds(std::int64_t samples, int dof, double& lo, double& hi);

struct SimulationReport {
  std::string scenario;       // scenario name
  std::string scenario_file;  // path given with --scenario, empty for the built-in reference
  std::string controller;
  std::string plant;
  Outcome outcome = Outcome::kTimeout;
  std::string outcome_detail;
  std::vector<std::string> failed_checks;  // [touchdown] keys that failed
  std::optional<TouchdownReport> touchdown;
  double min_height = 0.0;                   // [m] minimum lowest-point height over the run
  std::int64_t ticks = 0;                    // controller calls
  std::int64_t command_bounds_violated = 0;  // finite commands outside the [vehicle] limits (beyond tolerance)
  std::int64_t nonfinite_commands = 0;       // commands with a NaN / inf component
  std::int64_t plant_clamps = 0;             // commands the plant clamped to its own ([plant]) actuator limits
  std::int64_t overruns = 0;                 // ticks the controller's own clock reported late
  double thrust_impulse = 0.0;               // [N s] integral of the thrust the plant applied, until touchdown
                                             // (reported twice: thrust_impulse, and fuel_impulse)
  std::int64_t nozzle_reversals = 0;         // direction changes of the nozzle command (CommandSmoothness)
  double nozzle_total_variation = 0.0;       // [rad] sum over ticks of |nozzle command change|
  std::int64_t qp_cap_ticks = 0;             // ticks with a QP stopped at its iteration cap or the tick budget
  std::optional<double> fuel_used;           // [kg] propellant burnt (empty: the plant burns none)
  std::optional<bool> upright_after_contact;  // stayed upright touchdown.upright_time after contact (chipmunk)
  SampleStats solve_us;                      // [us] wall time of a tick's computation: feedback + preparation
  SampleStats feedback_us;                   // [us] wall time of Controller::step (measurement -> command)
  SampleStats prepare_us;                    // [us] wall time of Controller::prepare (after the command)
  std::int64_t feedback_fallbacks = 0;       // ticks whose command needed a QP at the measurement
  std::int64_t rti_refinements = 0;          // RTI refinement iterations kept, over all preparations
  std::int64_t rti_refinements_discarded = 0;  // ... and not kept
  SampleStats iterations;                    // solver iterations per tick
  std::map<std::string, std::int64_t> status_counts;
  double t_end = 0.0;                        // [s] simulated time at the end (touchdown time if any)
  Vec6 final_state = Vec6::Zero();           // true state at t_end
  double final_x_err = 0.0;                  // [m] final x - target.x
  TouchdownConfig tolerances;                // the scenario's [touchdown]
  double target_x = 0.0;                     // [m]
  double rate_hz = 0.0;                      // [Hz]
  double plant_step = 0.0;                   // [s] largest plant step
  std::optional<Vec6> prediction_error_max;  // max |predicted_next - true next state| per component
  std::optional<EstimatorReport> estimator;  // empty: the controller runs no navigation filter
  double wall_time_s = 0.0;                  // [s] wall-clock duration of the whole run
};

// JSON object with the docs/cli.md `simulate` fields (scenario, controller, plant, outcome, touchdown or null,
// min_height, ticks, command_bounds_violated, nonfinite_commands, solve_us{median,p99,max}, status_counts)
// plus the extras above.
nlohmann::ordered_json to_json(const SimulationReport& report);

}  // namespace rocket::sim
