#include "host_sim/controllers/mpc_controller.hpp"

#include "firmware/app/controller_settings.hpp"

namespace rocket::sim {
namespace detail {
std::unique_ptr<Controller> make_landing_double(const std::string& name, app::SolverMode mode);
std::unique_ptr<Controller> make_landing_float(const std::string& name, app::SolverMode mode);
std::unique_ptr<Controller> make_paper_double(const std::string& name, app::SolverMode mode);
}  // namespace detail

std::unique_ptr<Controller> make_mpc_controller(MpcVariant variant, const Scenario& /*scenario*/) {
  switch (variant) {
    case MpcVariant::Rti: return detail::make_landing_double("rti", app::SolverMode::RealTimeIteration);
    case MpcVariant::Sqp: return detail::make_landing_double("sqp", app::SolverMode::FullSqp);
    case MpcVariant::Paper: return detail::make_paper_double("paper", app::SolverMode::FullSqp);
    case MpcVariant::RtiFloat: return detail::make_landing_float("rti-f32", app::SolverMode::RealTimeIteration);
  }
  return nullptr;
}

}  // namespace rocket::sim
