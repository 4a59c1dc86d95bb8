#include "host_sim/controllers/registry.hpp"

#include "host_sim/controllers/mpc_controller.hpp"
#include "host_sim/controllers/pd_controller.hpp"
#if ROCKET_HAVE_IPOPT
#include "host_sim/controllers/ipopt_controller.hpp"
#endif

namespace rocket::sim {

void register_builtin_controllers(ControllerRegistry& registry) {
  registry.add("rti", "real-time iteration MPC, landing formulation (default)",
               [](const Scenario& s) { return make_mpc_controller(MpcVariant::Rti, s); });
  registry.add("sqp", "converged SQP MPC every tick, landing formulation",
               [](const Scenario& s) { return make_mpc_controller(MpcVariant::Sqp, s); });
  registry.add("paper", "the seed paper's formulation (N = 5, h = 1/50 s), converged SQP every tick",
               [](const Scenario& s) { return make_mpc_controller(MpcVariant::Paper, s); });
  registry.add("rti-f32", "real-time iteration MPC in single precision, landing formulation",
               [](const Scenario& s) { return make_mpc_controller(MpcVariant::RtiFloat, s); });
#if ROCKET_HAVE_IPOPT
  registry.add("ipopt", "Ipopt on the discretized landing problem every tick (reference, not real-time)",
               [](const Scenario& s) { return make_ipopt_controller(s); });
#else
  registry.reserve("ipopt", "Ipopt on the discretized landing problem (reference, not real-time; build without Ipopt)");
#endif
  registry.add("pd", "baseline cascaded PD law (host only; not expected to land within tolerances)",
               [](const Scenario&) { return std::make_unique<PdController>(); });
}

ControllerRegistry& controller_registry() {
  static ControllerRegistry registry = [] {
    ControllerRegistry r;
    register_builtin_controllers(r);
    return r;
  }();
  return registry;
}

std::unique_ptr<Controller> make_controller(const std::string& name, const Scenario& scenario) {
  return controller_registry().make(name, scenario);
}

}  // namespace rocket::sim
