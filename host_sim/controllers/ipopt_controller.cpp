#include "host_sim/controllers/ipopt_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "firmware/model/rk4_integrator.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "host_sim/instances/landing_f64.hpp"

namespace rocket::sim {

void shift_plan(double interval, double dt, ipopt::StateTrajectory& x, ipopt::InputTrajectory& u) {
  constexpr std::size_t Ns = ipopt::kNodes;
  const ipopt::StateTrajectory x_old = x;
  const ipopt::InputTrajectory u_old = u;
  for (std::size_t k = 0; k <= Ns; ++k) {
    const double tau = (static_cast<double>(k) * interval + dt) / interval;  // position in old intervals
    std::size_t j = static_cast<std::size_t>(tau);
    double f = tau - static_cast<double>(j);
    if (j >= Ns) {
      j = Ns;
      f = 0.0;
    }
    x[k] = f > 0.0 ? ipopt::State(x_old[j] + f * (x_old[j + 1] - x_old[j])) : x_old[j];
    if (k < Ns) u[k] = u_old[std::min(j, Ns - 1)];
  }
}

namespace {

class IpoptController final : public Controller {
 public:
  explicit IpoptController(const ipopt::IpoptOptions& options) : options_(options) {}

  void reset(const Scenario& scenario) override {
    config_ = ocp_config_from_scenario<double>(scenario, true);
    params_ = model::model_parameters(config_.vehicle);
    tick_ = 1.0 / scenario.simulation.rate_hz;
    solver_ = std::make_unique<ipopt::IpoptLandingSolver>(config_, options_);
    if (!cold_) cold_ = std::make_unique<Sqp>();
    cold_->configure(config_, mpc::SqpSettings<double>{});
    have_plan_ = false;
    last_command_.setZero();  // as the flight controller: nothing commanded before the first tick
  }

  ControllerOutput step(double /*t*/, const Vec6& measurement) override {
    // The OCP's state: the measurement and the command in flight (mpc/ocp_model.hpp).
    const ipopt::State x0 = mpc::OcpModel<double, ipopt::Dims>::augment(measurement, last_command_);
    if (have_plan_) {
      shift_plan(config_.interval, tick_, x_, u_);
    } else {
      cold_->cold_start(x0);  // the same first guess the SQP gets
      x_ = cold_->states();
      u_ = cold_->inputs();
    }
    x_[0] = x0;
    const ipopt::IpoptResult r = solver_->solve(x0, x_, u_);
    ControllerOutput out;
    out.status = r.status;
    out.iterations = r.iterations;
    out.solve_us = r.solve_us;
    out.cost = r.objective;
    out.kkt = r.kkt_error;
    const bool usable = r.u[0].allFinite() && (r.solved || r.return_status == 1 /* acceptable */ ||
                                                r.return_status == -1 /* max iterations */);
    if (usable) {
      x_ = r.x;
      u_ = r.u;
      have_plan_ = true;
    }
    // Otherwise the shifted previous plan (or the cold guess) is flown.
    Vec2 u = u_[0];
    const auto& v = config_.vehicle;
    u[0] = std::clamp(u[0], v.thrust_min, v.thrust_max);
    u[1] = std::clamp(u[1], -v.nozzle_max, v.nozzle_max);
    out.thrust = u[0];
    out.nozzle = u[1];
    last_command_ = u;
    out.predicted_next = model::rk4_step<1>(measurement, u, params_, tick_);
    return out;
  }

  std::string name() const override { return "ipopt"; }

 private:
  using Sqp = mpc::SqpSolver<double, ipopt::Dims>;
  ipopt::IpoptOptions options_;
  mpc::OcpConfig<double> config_{};
  model::ModelParams<double> params_ = model::ModelParams<double>::Zero();
  double tick_ = 0.02;  // [s]
  std::unique_ptr<ipopt::IpoptLandingSolver> solver_;
  std::unique_ptr<Sqp> cold_;  // only for the cold-start guess (large: kept off the stack)
  bool have_plan_ = false;
  ipopt::StateTrajectory x_{};
  ipopt::InputTrajectory u_{};
  Vec2 last_command_ = Vec2::Zero();  // [N, rad] the command in flight
};

}  // namespace

std::unique_ptr<Controller> make_ipopt_controller(const Scenario& scenario, const ipopt::IpoptOptions& options) {
  (void)scenario;  // configured in reset()
  return std::make_unique<IpoptController>(options);
}

}  // namespace rocket::sim
