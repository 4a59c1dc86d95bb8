// The steady-state target of offset-free MPC (firmware/mpc/steady_state.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/model/continuous_model.hpp"
#include "firmware/mpc/steady_state.hpp"

namespace rocket::mpc {
namespace {

TEST(SteadyHover, WithoutDisturbanceIsTheUprightHover) {
  const auto v = model::reference_vehicle<double>();
  const SteadyState<double> h = steady_hover(v, model::Disturbance<double>(model::Disturbance<double>::Zero()));
  ASSERT_TRUE(h.valid);
  EXPECT_NEAR(h.alpha, 0.0, 1e-12);
  EXPECT_NEAR(h.nozzle, 0.0, 1e-12);
  EXPECT_NEAR(h.thrust, v.mass * v.gravity, 1e-9);
}

TEST(SteadyHover, HoldsTheVehicleStillAgainstTheDisturbance) {
  auto v = model::reference_vehicle<double>();
  v.mass = 33.0;
  for (const auto& d : {model::Disturbance<double>(0.33, 0.0, 0.0), model::Disturbance<double>(-0.8, 0.5, 0.02),
                        model::Disturbance<double>(0.2, -1.0, -0.05)}) {
    const SteadyState<double> h = steady_hover(v, d);
    ASSERT_TRUE(h.valid);
    model::State<double> s = model::State<double>::Zero();
    s[gen::kAlpha] = h.alpha;
    const model::State<double> f =
        model::continuous_dynamics(s, model::Input<double>(h.thrust, h.nozzle), model::model_parameters(v, d));
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-9) << d.transpose();
    EXPECT_LT(h.alpha * d[0], 0.0);  // leans into a side disturbance
  }
}

TEST(SteadyHover, BeyondTheActuatorsFallsBackToTheNominalHover) {
  const auto v = model::reference_vehicle<double>();
  const SteadyState<double> h = steady_hover(v, model::Disturbance<double>(0.0, 0.0, 50.0));  // no nozzle can hold it
  EXPECT_FALSE(h.valid);
  EXPECT_EQ(h.thrust, v.mass * v.gravity);
  EXPECT_EQ(h.alpha, 0.0);
  EXPECT_EQ(h.nozzle, 0.0);
}

}  // namespace
}  // namespace rocket::mpc
