// The detectability argument of docs/estimation.md, computed on the generated model: at hover, the
// disturbance-augmented system is detectable (rank [A - I, Bd; C, 0] = n + nd) for both measurement models;
// a mass state added to it is not (the rank stays n + nd: at constant thrust a mass error and d_y act alike),
// and becomes observable once the thrust varies.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "firmware/generated/rocket_dims.hpp"
#include "firmware/model/continuous_model.hpp"
#include "firmware/model/vehicle_params.hpp"

namespace rocket::model {
namespace {

constexpr double kTick = 0.02;  // [s]
constexpr int kNa = kNx + kNd + 1;  // [s; d; m]
using Augmented = Eigen::Matrix<double, kNa, kNa>;

// Phi of [s; d; m] over one tick (second order in F tick, as the filter propagates its covariance).
Augmented transition(const State<double>& s, const Input<double>& u, const ModelParams<double>& p) {
  State<double> f;
  StateJacobian<double> A;
  InputJacobian<double> B;
  continuous_jacobians(s, u, p, f, A, B);
  const ParameterJacobian<double> P = continuous_parameter_jacobian(s, u, p);
  Augmented F = Augmented::Zero();
  F.topLeftCorner<kNx, kNx>() = A;
  F.block<kNx, kNd>(0, kNx) = P.block<kNx, kNd>(0, gen::kDisturbanceX);
  F.block<kNx, 1>(0, kNx + kNd) = P.col(gen::kMass);
  const Augmented Fh = F * kTick;
  return Augmented::Identity() + Fh + 0.5 * Fh * Fh;
}

int rank(const Eigen::MatrixXd& m) {
  Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  lu.setThreshold(1e-9);
  return static_cast<int>(lu.rank());
}

// [A - I, Bd; C, 0] with the first `na` augmented states (9: s and d; 10: with the mass).
Eigen::MatrixXd pbh_at_one(const Augmented& Phi, int rows, int na) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(kNx + rows, na);
  m.topRows(kNx) = Phi.topLeftCorner(kNx, na);
  m.topLeftCorner(kNx, kNx) -= Eigen::MatrixXd::Identity(kNx, kNx);
  m.bottomLeftCorner(rows, rows) = Eigen::MatrixXd::Identity(rows, rows);  // C picks the first `rows` states
  return m;
}

struct Hover {
  VehicleParams<double> v = reference_vehicle<double>();
  ModelParams<double> p = model_parameters(v);
  State<double> s = (State<double>() << 400, 50, 0, 0, 0, 0).finished();
  Input<double> u = Input<double>(v.mass * v.gravity, 0.0);
};

TEST(Detectability, DisturbanceAugmentedModelIsDetectableForBothMeasurementModels) {
  const Hover h;
  const Augmented Phi = transition(h.s, h.u, h.p);
  EXPECT_EQ(rank(pbh_at_one(Phi, 6, kNx + kNd)), kNx + kNd);  // full state
  EXPECT_EQ(rank(pbh_at_one(Phi, 3, kNx + kNd)), kNx + kNd);  // x, y, alpha only
}

TEST(Detectability, MassAndVerticalDisturbanceCannotBeToldApartAtConstantThrust) {
  const Hover h;
  const Augmented Phi = transition(h.s, h.u, h.p);
  EXPECT_EQ(rank(pbh_at_one(Phi, 6, kNa)), kNa - 1);
  EXPECT_EQ(rank(pbh_at_one(Phi, 3, kNa)), kNa - 1);
}

// Observability matrix [C; C Phi_0; C Phi_1 Phi_0; ...] of the time-varying augmented system over 2 s.
int observability_rank(bool vary_thrust) {
  const Hover h;
  Eigen::MatrixXd O(0, kNa);
  Augmented product = Augmented::Identity();
  for (int k = 0; k < 100; ++k) {
    Eigen::MatrixXd rows(O.rows() + 3, kNa);
    rows << O, product.topRows(3);
    O = rows;
    const double thrust = h.u[0] + (vary_thrust ? 60.0 * std::sin(0.13 * k) : 0.0);
    product = transition(h.s, Input<double>(thrust, 0.0), h.p) * product;
  }
  // Scale columns: the mass column is small (F / m^2 per kg) next to the position columns.
  for (int j = 0; j < kNa; ++j) O.col(j) /= O.col(j).norm();
  return rank(O);
}

TEST(Detectability, VaryingThrustMakesTheMassObservable) {
  EXPECT_EQ(observability_rank(false), kNa - 1);
  EXPECT_EQ(observability_rank(true), kNa);
}

}  // namespace
}  // namespace rocket::model
