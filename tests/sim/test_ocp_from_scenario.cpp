// One formulation -> OcpConfig mapping (mpc::make_ocp_config): the scenario's path
// (host_sim/controllers/ocp_from_scenario.hpp) and the firmware's built-in configurations agree, and a
// scenario's values reach the configuration.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "firmware/mpc/formulation_fields.hpp"
#include "firmware/mpc/ocp_config.hpp"
#include "host_sim/controllers/ocp_from_scenario.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_error.hpp"
#include "host_sim/scenario/scenario_schema.hpp"

namespace rocket::sim {
namespace {

// A formulation's fields in schema order, as numbers (name, value) per entry.
std::vector<std::pair<std::string, double>> flattened(FormulationConfig& c) {
  std::vector<std::pair<std::string, double>> out;
  visit_fields(c, [&](const char* name, auto& field, const auto&) {
    using F = std::decay_t<decltype(field)>;
    if constexpr (std::is_arithmetic_v<F>) {
      out.emplace_back(name, static_cast<double>(field));
    } else {
      for (int i = 0; i < field.size(); ++i) out.emplace_back(name, field[i]);
    }
  });
  return out;
}

// Every key of the scenario schema's [formulation.*] table (scenario_schema.hpp) except the compile-time
// sizes goes through mpc::copy_formulation: each field gets its own value, and the copy must carry them all,
// so a field left out of the visitor of firmware/mpc/formulation_fields.hpp fails here.
TEST(FormulationFields, CopyCarriesEverySchemaField) {
  FormulationConfig a;
  double next = 1.0;
  visit_fields(a, [&](const char*, auto& field, const auto&) {
    using F = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<F, bool>) {
      field = true;
    } else if constexpr (std::is_arithmetic_v<F>) {
      field = static_cast<F>(next);
      next += 1.0;
    } else {
      for (int i = 0; i < field.size(); ++i) field[i] = (next += 1.0);
    }
  });
  FormulationConfig b;
  visit_fields(b, [](const char*, auto& field, const auto&) {  // every field different from a's
    using F = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<F, bool>) {
      field = false;
    } else if constexpr (std::is_arithmetic_v<F>) {
      field = F(0);
    } else {
      field.setZero();
    }
  });
  mpc::copy_formulation(b, a);
  b.horizon = a.horizon;  // compile-time sizes (ocp_dims.hpp): not runtime members
  b.substeps = a.substeps;
  EXPECT_EQ(flattened(b), flattened(a));
}

void expect_same(const mpc::OcpConfig<double>& a, const mpc::OcpConfig<double>& b) {
  EXPECT_EQ(a.interval, b.interval);
  EXPECT_EQ(a.vehicle.mass, b.vehicle.mass);
  EXPECT_EQ(a.vehicle.length, b.vehicle.length);
  EXPECT_EQ(a.vehicle.width, b.vehicle.width);
  EXPECT_EQ(a.vehicle.gravity, b.vehicle.gravity);
  EXPECT_EQ(a.vehicle.thrust_min, b.vehicle.thrust_min);
  EXPECT_EQ(a.vehicle.thrust_max, b.vehicle.thrust_max);
  EXPECT_EQ(a.vehicle.nozzle_max, b.vehicle.nozzle_max);
  EXPECT_EQ(a.state_weight, b.state_weight);
  EXPECT_EQ(a.input_weight, b.input_weight);
  EXPECT_EQ(a.terminal_state_weight, b.terminal_state_weight);
  EXPECT_EQ(a.terminal_input_weight, b.terminal_input_weight);
  EXPECT_EQ(a.state_reference, b.state_reference);
  EXPECT_EQ(a.input_reference, b.input_reference);
  EXPECT_EQ(a.ground_floor_enabled, b.ground_floor_enabled);
  EXPECT_EQ(a.ground_floor, b.ground_floor);
  EXPECT_EQ(a.alpha_bound_enabled, b.alpha_bound_enabled);
  EXPECT_EQ(a.alpha_max, b.alpha_max);
  EXPECT_EQ(a.sink_rate_enabled, b.sink_rate_enabled);
  EXPECT_EQ(a.sink_rate_gain, b.sink_rate_gain);
  EXPECT_EQ(a.sink_rate_min, b.sink_rate_min);
  EXPECT_EQ(a.glide_slope, b.glide_slope);
  EXPECT_EQ(a.glide_offset, b.glide_offset);
  EXPECT_EQ(a.lateral_speed_gain, b.lateral_speed_gain);
  EXPECT_EQ(a.lateral_speed_min, b.lateral_speed_min);
  EXPECT_EQ(a.lateral_speed_onset, b.lateral_speed_onset);
  EXPECT_EQ(a.soft_l1, b.soft_l1);
  EXPECT_EQ(a.soft_l2, b.soft_l2);
  EXPECT_EQ(a.thrust_floor, b.thrust_floor);
  EXPECT_EQ(a.input_rate_weight, b.input_rate_weight);
  EXPECT_EQ(a.fuel_weight, b.fuel_weight);
}

TEST(OcpFromScenario, ReferenceScenarioGivesTheBuiltInConfigurations) {
  const Scenario s = reference_scenario();
  expect_same(ocp_config_from_scenario<double>(s, true), mpc::landing_config<double>());
  expect_same(ocp_config_from_scenario<double>(s, false), mpc::paper_config<double>());
  EXPECT_EQ(mpc::landing_config<double>().input_reference[gen::kThrust], mpc::landing_config<double>().hover_thrust());
  EXPECT_EQ(mpc::paper_config<double>().input_reference[gen::kThrust], 0.0);
}

TEST(OcpFromScenario, ScenarioValuesReachTheConfiguration) {
  Scenario s = reference_scenario();
  s.vehicle.mass = 42.0;
  s.target.x = 250.0;
  s.formulation.landing.Q(gen::kVx) = 7.5;
  s.formulation.landing.Rf(gen::kNozzle) = 3.25;
  s.formulation.landing.glide_slope = 0.0;
  s.formulation.landing.input_rate_weight(gen::kNozzle) = 12.5;
  s.formulation.landing.fuel_weight = 0.02;
  s.formulation.landing.lateral_speed_gain = 0.3;  // mapped even where the compiled rows cannot hold it
  s.formulation.landing.lateral_speed_min = 0.07;
  s.formulation.landing.lateral_speed_onset = 0.8;
  const mpc::OcpConfig<double> c = ocp_config_from_scenario<double>(s, true);
  EXPECT_EQ(c.vehicle.mass, 42.0);
  EXPECT_EQ(c.pad_x(), 250.0);
  EXPECT_EQ(c.state_weight[gen::kVx], 7.5);
  EXPECT_EQ(c.terminal_input_weight[gen::kNozzle], 3.25);
  EXPECT_EQ(c.input_reference[gen::kThrust], 42.0 * c.vehicle.gravity);  // hover of the scenario's vehicle
  EXPECT_EQ(c.input_rate_weight[gen::kNozzle], 12.5);
  EXPECT_EQ(c.fuel_weight, 0.02);
  EXPECT_EQ(c.lateral_speed_gain, 0.3);
  EXPECT_EQ(c.lateral_speed_min, 0.07);
  EXPECT_EQ(c.lateral_speed_onset, 0.8);
  EXPECT_FALSE(c.glide_slope_enabled());
  EXPECT_TRUE(mpc::landing_config<double>().glide_slope_enabled());
}

TEST(OcpFromScenario, LateralSpeedLimitNeedsTheRowsCompiledIn) {
  Scenario s = reference_scenario();
  s.formulation.landing.lateral_speed_gain = 0.25;
  if (mpc::LandingOcpDims::ng >= 5) {
    EXPECT_NO_THROW(validate(s));
  } else {
    EXPECT_THROW(validate(s), ScenarioError);
  }
  s.formulation.landing.lateral_speed_gain = 0.0;
  EXPECT_NO_THROW(validate(s));
}

}  // namespace
}  // namespace rocket::sim
