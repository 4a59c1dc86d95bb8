#include "host_sim/sim/simulator.hpp"

#include "host_sim/sim/command_smoothness.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <utility>

#include "host_sim/common/portable_random.hpp"
#include "host_sim/sim/actuator_model.hpp"
#include "host_sim/sim/fault_schedule.hpp"

namespace rocket::sim {
namespace {

// Measurement noise: zero-mean Gaussian per component with disturbance.noise_std, seeded by disturbance.seed
// (portable: the same seed gives the same noise on every platform).
class MeasurementNoise {
 public:
  explicit MeasurementNoise(const DisturbanceConfig& d)
      : std_(d.noise_std), active_(!d.noise_std.isZero(0.0)), rng_(static_cast<std::uint64_t>(d.seed)) {}

  Vec6 apply(const Vec6& s) {
    if (!active_) {
      return s;
    }
    Vec6 m = s;
    for (int i = 0; i < kStateSize; ++i) {
      if (std_(i) > 0.0) {
        m(i) += std_(i) * rng_.normal();
      }
    }
    return m;
  }

 private:
  Vec6 std_;
  bool active_;
  Xoshiro256ss rng_;
};

}  // namespace

SimulationResult simulate(const Scenario& scenario, Controller& controller, Plant& plant,
                          const SimulationOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();

  const VehicleConfig& veh = scenario.vehicle;
  const DisturbanceConfig& dist = scenario.disturbance;
  const double period = 1.0 / scenario.simulation.rate_hz;  // [s]
  const double t_max = scenario.simulation.t_max;           // [s]
  const double thrust_tol = kCommandBoundsTolerance * (veh.thrust_max - veh.thrust_min);
  const double nozzle_tol = kCommandBoundsTolerance * 2.0 * veh.nozzle_max;

  controller.reset(scenario);
  plant.reset(0.0, scenario.initial.state);
  MeasurementNoise noise(dist);
  MeasurementFaults faults(scenario.faults);
  // Sensor delay: the measurement of sensor_delay_ticks ticks ago (before the first ones exist, the biased
  // initial state).
  std::deque<Vec6> sensor(static_cast<std::size_t>(dist.sensor_delay_ticks), scenario.initial.state + dist.sensor_bias);

  SimulationResult result;
  SimulationReport& rep = result.report;
  rep.scenario = scenario.name;
  rep.scenario_file = options.scenario_file;
  rep.controller = options.controller_name.empty() ? controller.name() : options.controller_name;
  rep.plant = options.plant_name.empty() ? plant.name() : options.plant_name;
  rep.tolerances = scenario.touchdown;
  rep.target_x = scenario.target.x;
  rep.rate_hz = scenario.simulation.rate_hz;
  rep.plant_step = scenario.simulation.plant_step;

  Vec2 held(veh.thrust_min, 0.0);  // last sane command (fallback for non-finite output)
  std::deque<Vec2> pipeline(static_cast<std::size_t>(dist.delay_ticks), held);
  ActuatorModel actuators(dist, held);
  std::vector<double> step_us;
  std::vector<double> feedback_us;
  std::vector<double> prepare_us;
  std::vector<double> iterations;
  CommandSmoothness nozzle_smoothness;  // of the commands the checks passed on (`held`), until touchdown
  std::optional<Vec6> pred_err;
  Vec6 pred_err_sq = Vec6::Zero();  // sum of squared one-tick prediction errors
  std::int64_t pred_count = 0;
  std::optional<EstimatorReport> est;
  double nis_sum = 0.0;
  bool diverged = false;
  std::string why_diverged;

  for (std::int64_t k = 0; !plant.touchdown(); ++k) {
    const double t = static_cast<double>(k) * period;
    if (t >= t_max - 1.0e-9 * period) {
      break;
    }
    TickRecord rec;
    rec.t = t;
    rec.state = plant.state();
    rec.lowest_point = plant.lowest_point_height();
    sensor.push_back(noise.apply(rec.state) + dist.sensor_bias);
    const Vec6 measured = sensor.front();
    sensor.pop_front();
    const std::optional<Vec6> received = faults.apply(t, measured);
    rec.measurement = received.value_or(Vec6::Constant(std::numeric_limits<double>::quiet_NaN()));

    const auto t0 = Clock::now();
    std::optional<ControllerOutput> maybe_out =
        received ? std::optional<ControllerOutput>(controller.step(t, *received)) : controller.step_without_measurement(t);
    const auto t1 = Clock::now();
    ControllerOutput held_out;  // the output when the controller had no path for a missing measurement
    const bool prepare_late = controller.prepare(t, maybe_out ? *maybe_out : held_out);  // after the command went out
    const auto t2 = Clock::now();
    if (!maybe_out) {  // no measurement, and the controller has no path for that: hold the last command
      maybe_out.emplace();
      maybe_out->thrust = held(gen::kThrust);
      maybe_out->nozzle = held(gen::kNozzle);
      maybe_out->status = "measurement_missing";
    }
    const ControllerOutput& out = *maybe_out;
    rec.overrun = out.overrun || prepare_late;
    rep.overruns += rec.overrun ? 1 : 0;
    rec.feedback_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    rec.prepare_us = std::chrono::duration<double, std::micro>(t2 - t1).count();
    rec.step_us = rec.feedback_us + rec.prepare_us;
    rec.feedback_fallback = out.feedback_fallback;
    rep.feedback_fallbacks += out.feedback_fallback ? 1 : 0;

    rec.command = Vec2(out.thrust, out.nozzle);
    rec.status = out.status;
    rec.iterations = out.iterations;
    rec.solver_us = out.solve_us;
    rec.cost = out.cost;
    rec.kkt = out.kkt;
    rec.predicted_next = out.predicted_next;

    Vec2 sane;
    if (!rec.command.allFinite()) {
      rec.nonfinite = true;
      ++rep.nonfinite_commands;
      sane = held;
    } else {
      const double F = rec.command(gen::kThrust);
      const double theta = rec.command(gen::kNozzle);
      rec.out_of_bounds = F < veh.thrust_min - thrust_tol || F > veh.thrust_max + thrust_tol ||
                          std::abs(theta) > veh.nozzle_max + nozzle_tol;
      rep.command_bounds_violated += rec.out_of_bounds ? 1 : 0;
      sane = Vec2(std::clamp(F, veh.thrust_min, veh.thrust_max), std::clamp(theta, -veh.nozzle_max, veh.nozzle_max));
    }
    held = sane;
    nozzle_smoothness.add(sane(gen::kNozzle));
    rep.qp_cap_ticks += out.qp_at_cap ? 1 : 0;
    rep.rti_refinements += out.refinements;
    rep.rti_refinements_discarded += out.refinements_discarded;
    pipeline.push_back(sane);
    Vec2 actuator = pipeline.front();
    pipeline.pop_front();
    actuator(gen::kThrust) = dist.thrust_scale * actuator(gen::kThrust) + dist.thrust_bias;
    actuator(gen::kNozzle) += dist.nozzle_bias;

    const double t_next = static_cast<double>(k + 1) * period;
    const PlantAdvance adv = actuators.advance(plant, actuator, t_next - plant.time());
    rep.thrust_impulse += adv.impulse;
    rec.applied = adv.applied;
    rec.plant_clamped = adv.clamped;
    rep.plant_clamps += adv.clamped ? 1 : 0;

    ++rep.ticks;
    ++rep.status_counts[rec.status];
    step_us.push_back(rec.step_us);
    feedback_us.push_back(rec.feedback_us);
    prepare_us.push_back(rec.prepare_us);
    iterations.push_back(static_cast<double>(rec.iterations));

    if (!adv.touched_down && rec.predicted_next) {
      const Vec6 err = (*rec.predicted_next - plant.state()).cwiseAbs();
      pred_err = pred_err ? Vec6(pred_err->cwiseMax(err)) : err;
      pred_err_sq += err.cwiseProduct(err);
      ++pred_count;
    }
    if (out.estimator) {
      if (!est) est.emplace();
      est->disturbance = out.estimator->disturbance;
      est->mass = out.estimator->mass;
      est->mass_excited_ticks += out.estimator->mass_excited ? 1 : 0;
      if (out.estimator->nis_rows > 0) {
        ++est->corrections;
        est->nis_dof = out.estimator->nis_rows;
        nis_sum += out.estimator->nis;
      }
    }
    if (options.on_tick) {
      options.on_tick(rec);
    }
    if (options.record_log) {
      result.log.push_back(std::move(rec));
    }
    if (!adv.touched_down) {
      why_diverged = divergence_reason(plant.state(), scenario);
      if (!why_diverged.empty()) {
        diverged = true;
        break;
      }
    }
  }

  const OutcomeDecision decision = classify_outcome(plant.touchdown(), diverged, why_diverged, scenario);
  rep.outcome = decision.outcome;
  rep.outcome_detail = decision.detail;
  rep.failed_checks = decision.failed_checks;
  if (const auto& td = plant.touchdown()) {
    TouchdownReport r;
    r.t = td->t;
    r.x = td->state(gen::kX);
    r.y = td->state(gen::kY);
    r.alpha = td->state(gen::kAlpha);
    r.vx = td->state(gen::kVx);
    r.vy = td->state(gen::kVy);
    r.alpha_rate = td->state(gen::kAlphaRate);
    r.x_err = r.x - scenario.target.x;
    rep.touchdown = r;
  }
  rep.min_height = plant.min_lowest_point_height();
  rep.solve_us = compute_stats(std::move(step_us));
  rep.feedback_us = compute_stats(std::move(feedback_us));
  rep.prepare_us = compute_stats(std::move(prepare_us));
  rep.iterations = compute_stats(std::move(iterations));
  rep.nozzle_reversals = nozzle_smoothness.reversals();
  rep.nozzle_total_variation = nozzle_smoothness.total_variation();
  rep.t_end = plant.time();
  rep.fuel_used = plant.fuel_used();
  if (plant.touchdown()) rep.upright_after_contact = plant.touchdown()->upright;
  rep.final_state = plant.state();
  rep.final_x_err = rep.final_state(gen::kX) - scenario.target.x;
  rep.prediction_error_max = pred_err;
  if (est) {
    est->plant_mass = plant.mass();
    est->nis_mean = est->corrections > 0 ? nis_sum / static_cast<double>(est->corrections) : 0.0;
    nis_bounds(est->corrections, est->nis_dof, est->nis_bound_lo, est->nis_bound_hi);
    if (pred_count > 0) est->prediction_error_rms = (pred_err_sq / static_cast<double>(pred_count)).cwiseSqrt();
    rep.estimator = est;
  }
  rep.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace rocket::sim
