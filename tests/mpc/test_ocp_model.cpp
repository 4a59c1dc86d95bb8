// The OCP's state with the previous inputs (firmware/mpc/ocp_model.hpp) and the input-rate cost
// (firmware/mpc/ocp_qp_builder.hpp): the augmented dynamics, their exact derivatives, and the QP data's
// stage costs equal to the formulation's cost.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/ocp_model.hpp"
#include "firmware/mpc/ocp_qp_builder.hpp"

namespace rocket::mpc {
namespace {

using T = double;
// The landing layout with both previous inputs as states (the host flight build's, kLandingRateStates = 2).
using Dims = OcpDims<LandingOcpDims::horizon, LandingOcpDims::substeps, kLandingStateBounds, kLandingGeneralRows, 2>;
using Model = OcpModel<T, Dims>;
using State = Model::State;
using Input = model::Input<T>;
static_assert(Model::NR == 2 && Model::NX == 8, "this layout carries the previous thrust and nozzle");

State sample_state() {
  model::State<T> s;
  s << 420.0, 80.0, 0.3, -4.0, -15.0, 0.1;
  return Model::augment(s, Input(350.0, -0.12));
}

TEST(OcpModel, AugmentKeepsTheVehicleStateAndTheInputsInFlight) {
  const State x = sample_state();
  EXPECT_EQ(Model::vehicle(x)[gen::kY], 80.0);
  EXPECT_EQ(x[Model::NS + 0], 350.0);  // thrust in flight
  EXPECT_EQ(x[Model::NS + 1], -0.12);  // nozzle in flight
}

TEST(OcpModel, StepIsTheVehicleRk4AndTheInputsJustApplied) {
  const State x = sample_state();
  const Input u(400.0, 0.05);
  const auto p = model::model_parameters(landing_config<T>().vehicle);
  const State next = Model::step<1>(x, u, p, 0.1);
  const model::State<T> s_next = model::rk4_step<1>(Model::vehicle(x), u, p, 0.1);
  EXPECT_EQ(Model::vehicle(next), s_next);
  EXPECT_EQ(next[Model::NS + 0], 400.0);
  EXPECT_EQ(next[Model::NS + 1], 0.05);
}

TEST(OcpModel, SensitivitiesMatchCentralDifferences) {
  const State x = sample_state();
  const Input u(400.0, 0.05);
  const auto p = model::model_parameters(landing_config<T>().vehicle);
  State next;
  Model::StateJacobian A;
  Model::InputJacobian B;
  Model::step_with_sensitivities<1>(x, u, p, 0.1, next, A, B);
  EXPECT_EQ(next, Model::step<1>(x, u, p, 0.1));
  // Central differences with e = 1e-6 max(1, |x_j|): truncation e^2 / 6 |F'''| ~ 1e-13 (F is smooth on this
  // scale); rounding: each step's state (|next| <= 420 m, ulp 5.7e-14) carries a few half-ulps from the RK4
  // sums, ~1.4e-13, and the quotient divides two of them by 2 e >= 2e-6: <= 1.4e-7 in the worst case. 1e-6 is
  // 7 x that.
  for (int j = 0; j < Model::NX; ++j) {
    const T e = 1e-6 * std::fmax(1.0, std::fabs(x[j]));
    State xp = x, xm = x;
    xp[j] += e;
    xm[j] -= e;
    const State col = (Model::step<1>(xp, u, p, 0.1) - Model::step<1>(xm, u, p, 0.1)) / (2 * e);
    EXPECT_LT((col - A.col(j)).cwiseAbs().maxCoeff(), 1e-6) << "state " << j;
  }
  for (int j = 0; j < Model::NU; ++j) {
    const T e = 1e-6 * std::fmax(1.0, std::fabs(u[j]));
    Input up = u, um = u;
    up[j] += e;
    um[j] -= e;
    const State col = (Model::step<1>(x, up, p, 0.1) - Model::step<1>(x, um, p, 0.1)) / (2 * e);
    EXPECT_LT((col - B.col(j)).cwiseAbs().maxCoeff(), 1e-6) << "input " << j;
  }
}

TEST(OcpModel, LagrangianHessianIsTheVehiclesEmbedded) {
  const State x = sample_state();
  const Input u(400.0, 0.05);
  const auto p = model::model_parameters(landing_config<T>().vehicle);
  State mu;
  mu << 1.0, -2.0, 30.0, 0.5, 4.0, -7.0, 11.0, 13.0;  // the previous-input rows are linear: no curvature
  Model::StateInputHessian H;
  Model::lagrangian_hessian<1>(x, u, p, 0.1, mu, H);
  const model::StateInputHessian<T> Hs = model::rk4_step_lagrangian_hessian<1>(
      Model::vehicle(x), u, p, 0.1, model::State<T>(mu.head<Model::NS>()));
  for (int r = 0; r < Model::NX + Model::NU; ++r) {
    for (int c = 0; c < Model::NX + Model::NU; ++c) {
      const bool rate_row = (r >= Model::NS && r < Model::NX) || (c >= Model::NS && c < Model::NX);
      const int rs = r < Model::NS ? r : r - Model::NR;  // index in the vehicle's [s; u]
      const int cs = c < Model::NS ? c : c - Model::NR;
      EXPECT_EQ(H(r, c), rate_row ? 0.0 : Hs(rs, cs)) << r << ", " << c;
    }
  }
}

using StateTrajectory = std::array<State, static_cast<std::size_t>(Dims::horizon) + 1>;
using InputTrajectory = std::array<Input, static_cast<std::size_t>(Dims::horizon)>;

void fill(StateTrajectory& x, InputTrajectory& u, T phase) {
  for (std::size_t k = 0; k < x.size(); ++k) {
    const T t = static_cast<T>(k);
    for (int i = 0; i < Model::NX; ++i) x[k][i] = 10.0 * std::sin(0.1 * t + phase + i);
    x[k][Model::NS] = 300.0 + 50.0 * std::cos(0.2 * t + phase);
  }
  for (std::size_t k = 0; k < u.size(); ++k) {
    const T t = static_cast<T>(k);
    u[k] << 320.0 + 40.0 * std::sin(0.3 * t + phase), 0.2 * std::cos(0.5 * t + phase);
  }
}

// The QP's quadratic model (mpc::ocp_objective on the Gauss-Newton data) and the formulation's cost differ by a
// constant only: the stage costs hold the whole cost, input rates and fuel included.
TEST(OcpModel, QpStageCostsAreTheFormulationsCostUpToAConstant) {
  OcpConfig<T> c = landing_config<T>();
  c.input_rate_weight << 2e-4, 0.7;
  c.fuel_weight = 0.03;
  auto d = std::make_unique<qp::OcpQpData<T, Dims::Qp>>();
  set_constant_terms<T, Dims>(c, *d);
  auto xa = std::make_unique<StateTrajectory>();
  auto xb = std::make_unique<StateTrajectory>();
  InputTrajectory ua, ub;
  fill(*xa, ua, 0.0);
  fill(*xb, ub, 1.3);
  const T qa = ocp_objective<T, Dims>(*d, *xa, ua) - nlp_objective<T, Dims>(c, *d, *xa, ua);
  const T qb = ocp_objective<T, Dims>(*d, *xb, ub) - nlp_objective<T, Dims>(c, *d, *xb, ub);
  const T scale = std::fabs(nlp_objective<T, Dims>(c, *d, *xa, ua));
  ASSERT_GT(scale, 1.0);
  EXPECT_NEAR(qa, qb, 1e-11 * scale);
}

TEST(OcpModel, HeldInputsCostNoRate) {
  OcpConfig<T> with = landing_config<T>();
  with.input_rate_weight << 1.0, 5.0;
  OcpConfig<T> without = with;
  without.input_rate_weight.setZero();
  auto x = std::make_unique<StateTrajectory>();
  InputTrajectory u;
  fill(*x, u, 0.4);
  const Input held(310.0, 0.1);
  for (auto& uk : u) uk = held;
  for (auto& xk : *x) xk.tail<Model::NR>() = held;  // every node: the same input in flight
  EXPECT_EQ((formulation_cost<T, Dims>(with, *x, u)), (formulation_cost<T, Dims>(without, *x, u)));
  (*x)[3][Model::NS + 1] = 0.0;  // a nozzle move of 0.1 rad into interval 3: (0.1 / h)^2 * 5
  const T h = with.interval;
  EXPECT_NEAR((formulation_cost<T, Dims>(with, *x, u)) - (formulation_cost<T, Dims>(without, *x, u)),
              5.0 * (0.1 / h) * (0.1 / h), 1e-9);
}

}  // namespace
}  // namespace rocket::mpc
