// reference_scenario(): the generated mission defaults (firmware/generated/mission_constants.hpp) plus the
// host-only defaults of [simulation] and [disturbance].
#include "firmware/generated/mission_constants.hpp"
#include "firmware/mpc/formulation_fields.hpp"
#include "host_sim/scenario/compiled_dims.hpp"
#include "host_sim/scenario/estimator_mapping.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {
namespace {

// The flight configuration flies with the navigation filter (docs/estimation.md).
constexpr bool kEstimatorOnByDefault = true;

// The scenario formulation of generated defaults f with the compiled sizes.
FormulationConfig formulation_from(const gen::FormulationDefaults& f, int horizon, int substeps) {
  FormulationConfig c;
  c.horizon = horizon;
  c.substeps = substeps;
  mpc::copy_formulation(c, f);  // every runtime member (firmware/mpc/formulation_fields.hpp)
  return c;
}

}  // namespace

EstimatorConfig default_estimator() {
  nav::EstimatorSettings<double> s;
  s.enabled = kEstimatorOnByDefault;
  return estimator_config_from_settings(s);
}

Scenario reference_scenario() {
  Scenario s;
  s.name = gen::kMissionName;
  s.vehicle = model::reference_vehicle<double>();
  for (int i = 0; i < kStateSize; ++i) {
    s.initial.state(i) = gen::kInitialState[i];
  }
  s.target.x = gen::kTargetX;
  s.touchdown.x_err = gen::kTouchdown.x_err;
  s.touchdown.vx = gen::kTouchdown.vx;
  s.touchdown.vy = gen::kTouchdown.vy;
  s.touchdown.alpha = gen::kTouchdown.alpha;
  s.touchdown.alpha_rate = gen::kTouchdown.alpha_rate;
  s.touchdown.t_max = gen::kTouchdown.t_max;
  static_cast<VehicleConfig&>(s.plant) = s.vehicle;
  s.plant.mass = gen::kPlant.mass;
  s.plant.length = gen::kPlant.length;
  s.formulation.paper = formulation_from(gen::kPaperFormulation, kCompiledPaperHorizon, kCompiledPaperSubsteps);
  s.formulation.landing = formulation_from(gen::kLandingFormulation, kCompiledLandingHorizon, kCompiledLandingSubsteps);
  s.simulation = SimulationConfig{};
  s.simulation.t_max = s.touchdown.t_max;
  s.disturbance = DisturbanceConfig{};
  return s;
}

}  // namespace rocket::sim
