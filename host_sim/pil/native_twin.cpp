#include "host_sim/pil/native_twin.hpp"

#include "firmware/app/flight_controller.hpp"
#include "firmware/targets/common/config_from_message.hpp"
#include "firmware/targets/common/target_formulation.hpp"
#include "host_sim/pil/target_config.hpp"

namespace rocket::sim::pil {
namespace {

class NativeTwin final : public Controller {
 public:
  NativeTwin() : fc_(std::make_unique<Flight>()) {}

  void reset(const Scenario& scenario) override {
    const comm::ConfigMsg m = config_from_scenario(scenario);
    fc_->configure(targets::ocp_from_config<double>(m), targets::target_sqp_settings<double>(),
                   targets::settings_from_config<double>(m), MonotonicClock{});
    // The pre-flight solve, as the target does on the Initialize message.
    const comm::InitializeMsg init = initialize_from_scenario(scenario);
    model::State<double> x0;
    for (int i = 0; i < 6; ++i) x0[i] = init.state[static_cast<std::size_t>(i)];
    (void)fc_->initialize(x0, static_cast<int>(init.sqp_iterations));
  }

  ControllerOutput step(double /*t*/, const Vec6& measurement) override {
    const model::State<double> x = measurement;
    const app::ControlOutput<double> o = fc_->feedback(x);
    ControllerOutput out;
    out.thrust = o.command.thrust;
    out.nozzle = o.command.nozzle;
    out.status = app::to_string(o.status);
    out.iterations = o.telemetry.qp_iterations;
    out.cost = o.telemetry.cost;
    out.kkt = o.telemetry.kkt;
    return out;
  }

  bool prepare(double /*t*/, ControllerOutput& /*out*/) override { return fc_->prepare().overrun; }

  std::string name() const override { return "native-target-formulation"; }

 private:
  using Flight = app::FlightController<double, targets::TargetLandingDims>;
  std::unique_ptr<Flight> fc_;  // large: off the stack
};

}  // namespace

std::unique_ptr<Controller> make_native_twin() { return std::make_unique<NativeTwin>(); }

}  // namespace rocket::sim::pil
