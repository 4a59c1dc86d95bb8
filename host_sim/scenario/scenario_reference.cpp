// reference_scenario(): the generated mission defaults (firmware/generated/mission_constants.hpp) plus the
// host-only defaults of [simulation] and [disturbance].
#include "firmware/generated/mission_constants.hpp"
#include "host_sim/scenario/compiled_dims.hpp"
#include "host_sim/scenario/estimator_mapping.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim {
namespace {

// The flight configuration flies with the navigation filter (docs/estimation.md).
constexpr bool kEstimatorOnByDefault = true;

FormulationConfig formulation_from(const gen::FormulationDefaults& f, int horizon, int substeps) {
  FormulationConfig c;
  c.horizon = horizon;
  c.interval = f.interval;
  c.substeps = substeps;
  for (int i = 0; i < kStateSize; ++i) {
    c.Q(i) = f.Q[i];
    c.Qf(i) = f.Qf[i];
  }
  for (int i = 0; i < kInputSize; ++i) {
    c.R(i) = f.R[i];
    c.Rf(i) = f.Rf[i];
    c.input_rate_weight(i) = f.input_rate_weight[i];
  }
  c.y_ref = f.y_ref;
  c.ground_floor_enabled = f.ground_floor_enabled;
  c.ground_floor = f.ground_floor;
  c.alpha_bound_enabled = f.alpha_bound_enabled;
  c.alpha_max = f.alpha_max;
  c.sink_rate_enabled = f.sink_rate_enabled;
  c.sink_rate_gain = f.sink_rate_gain;
  c.sink_rate_min = f.sink_rate_min;
  c.glide_slope = f.glide_slope;
  c.glide_offset = f.glide_offset;
  c.lateral_speed_gain = f.lateral_speed_gain;
  c.lateral_speed_min = f.lateral_speed_min;
  c.soft_l1 = f.soft_l1;
  c.soft_l2 = f.soft_l2;
  c.thrust_floor = f.thrust_floor;
  c.fuel_weight = f.fuel_weight;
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
