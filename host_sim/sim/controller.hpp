// Host-side controller interface of the closed-loop simulator, and a registry of controllers by name.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/common/types.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {

// The navigation filter's view after one tick (controllers that run one).
struct EstimatorTelemetry {
  Vec3 disturbance = Vec3::Zero();  // [m/s^2, m/s^2, rad/s^2] estimated disturbance accelerations
  double mass = 0.0;                // [kg] estimated mass
  double nis = 0.0;                 // normalized innovation squared of this tick's measurement
  int nis_rows = 0;                 // its degrees of freedom (0: no measurement corrected the filter)
  bool mass_excited = false;        // the mass was observable (the thrust varied enough)
};

// One control decision.
struct ControllerOutput {
  double thrust = 0.0;        // [N] commanded thrust F
  double nozzle = 0.0;        // [rad] commanded nozzle angle theta
  std::string status = "ok";  // solver status, counted in the report's status_counts (e.g. "solved")
  int iterations = 0;         // solver iterations this tick
  // [us] measurement-to-command time as measured by the controller itself (NaN = not reported). The
  // simulator separately times step() and prepare() with std::chrono::steady_clock: the report's
  // feedback_us, prepare_us and (their sum) solve_us.
  double solve_us = std::numeric_limits<double>::quiet_NaN();
  std::optional<Vec6> predicted_next;                      // predicted state one control period ahead (for the log)
  double cost = std::numeric_limits<double>::quiet_NaN();  // objective value (NaN = n/a)
  double kkt = std::numeric_limits<double>::quiet_NaN();   // KKT / optimality residual (NaN = n/a)
  bool overrun = false;  // the controller's own clock says the tick took longer than its period
  bool feedback_fallback = false;  // advanced-step RTI: the command needed a QP at the measurement
  bool qp_at_cap = false;  // a QP of this tick (feedback or preparation) stopped at its iteration cap or budget
  int refinements = 0;            // RTI refinement iterations of the preparation kept
  int refinements_discarded = 0;  // ... and not kept (their QP did not converge within the allowance)
  std::optional<EstimatorTelemetry> estimator;  // empty: no navigation filter
};

class Controller {
 public:
  virtual ~Controller();
  // Called by simulate() before the first step. The scenario gives the controller's model ([vehicle]),
  // the pad (target.x), the formulations and the control rate (simulation.rate_hz).
  virtual void reset(const Scenario& scenario) = 0;
  // Command for the control tick at time t [s] from the measured state (true state + measurement noise).
  virtual ControllerOutput step(double t, const Vec6& measurement) = 0;
  // Command for the tick at t [s] when no measurement arrived. Empty: this controller has no such path, and
  // the simulator holds the last command (status "measurement_missing").
  virtual std::optional<ControllerOutput> step_without_measurement(double t);
  // After the command of the tick at t went out: the controller's preparation for the next tick (default:
  // none). The simulator times it apart from step(). It completes `out`, that tick's output, with what the
  // preparation computed (predicted_next, the estimator's view). True: the controller's own clock says the
  // whole tick (step + prepare) took longer than its period.
  virtual bool prepare(double t, ControllerOutput& out);
  virtual std::string name() const = 0;
};

using ControllerFactory = std::function<std::unique_ptr<Controller>(const Scenario&)>;

// Controllers by name. A name is either available (has a factory) or reserved (a valid choice that this build
// does not provide yet).
class ControllerRegistry {
 public:
  // Registers (or replaces, also a reserved name) an available controller.
  void add(const std::string& name, const std::string& description, ControllerFactory factory);
  // Registers a valid name without a factory; make() reports it as not implemented yet.
  void reserve(const std::string& name, const std::string& description);

  bool contains(const std::string& name) const;      // available or reserved
  bool available(const std::string& name) const;     // has a factory
  std::vector<std::string> names() const;            // all, in registration order
  std::vector<std::string> available_names() const;  // with a factory, in registration order
  std::string description(const std::string& name) const;

  // New controller (not yet reset). Throws NotImplementedError for a reserved name, UnknownChoiceError for
  // an unknown one; both messages list the available names.
  std::unique_ptr<Controller> make(const std::string& name, const Scenario& scenario) const;

 private:
  struct Entry {
    std::string name;
    std::string description;
    ControllerFactory factory;  // empty for a reserved name
  };
  const Entry* find(const std::string& name) const;
  std::string available_list() const;

  std::vector<Entry> entries_;
};

}  // namespace rocket::sim
