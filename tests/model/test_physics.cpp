// Physical sanity of the model: closed-form free fall, hover, the signs of the conventions,
// the derived quantities and the lowest-point geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "firmware/generated/mission_constants.hpp"
#include "firmware/model/continuous_model.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "tests/model/model_test_util.hpp"

namespace rocket::model::test {
namespace {

const VehicleParams<double> kRef = reference_vehicle<double>();
const ModelParams<double> kP = model_parameters(kRef);

TEST(ModelPhysics, FreeFallMatchesClosedForm) {
  State<double> s0;
  s0 << 12.0, 800.0, 0.7, 3.0, -15.0, 0.2;
  const Input<double> u = Input<double>::Zero();
  State<double> s = s0;
  const double h = 0.1;
  for (int k = 1; k <= 50; ++k) {
    s = rk4_step<1>(s, u, kP, h);
    const double t = k * h;
    State<double> exact;
    exact << s0[0] + s0[3] * t, s0[1] + s0[4] * t - 0.5 * kRef.gravity * t * t, s0[2] + s0[5] * t, s0[3],
        s0[4] - kRef.gravity * t, s0[5];
    // With u = 0 the flow is polynomial (at most quadratic in t) and RK4 integrates it exactly: only rounding,
    // <= 50 steps x 4 sums x ulp(800) / 2 = 1.1e-11 m in the worst case; 1e-10 is 9 x that.
    ASSERT_LE((s - exact).cwiseAbs().maxCoeff(), 1e-10) << "t=" << t;
  }
}

TEST(ModelPhysics, HoverStaysPut) {
  State<double> s0;
  s0 << 400.0, 50.0, 0.0, 0.0, 0.0, 0.0;
  Input<double> u;
  u << kRef.mass * kRef.gravity, 0.0;
  EXPECT_LE(continuous_dynamics(s0, u, kP).cwiseAbs().maxCoeff(), 1e-14);
  State<double> s = s0;
  for (int k = 0; k < 300; ++k) s = rk4_step<3>(s, u, kP, 0.1);
  // The hover acceleration is a rounding residue (m g / m - g, <= 1e-14 above); over 30 s it moves y by
  // <= 1e-14 x 30^2 / 2 = 4.5e-12 m, plus the rounding of 900 substeps' 4 sums at 50 m (ulp 7.1e-15:
  // <= 1.3e-11). 1e-10 is 5 x their sum.
  EXPECT_LE((s - s0).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(ModelPhysics, PositiveNozzleAngleGivesNegativeAngularAcceleration) {
  std::mt19937_64 rng(17);
  for (int n = 0; n < 200; ++n) {
    EvalPoint pt = random_point(rng);
    pt.p.tail<kNd>().setZero();  // the vehicle's own torque only
    pt.u[gen::kThrust] = std::abs(pt.u[gen::kThrust]) + 1.0;
    pt.u[gen::kNozzle] = std::abs(pt.u[gen::kNozzle]) + 1e-3;
    const double r = gen::nozzle_arm(pt.p.data());
    const double inertia = gen::moment_of_inertia(pt.p.data());
    const State<double> f = continuous_dynamics(pt.s, pt.u, pt.p);
    ASSERT_LT(f[gen::kAlphaRate], 0.0);
    // The physical sign: alpha'' = -(r/I) F sin(theta) (the paper's + sign is an erratum).
    ASSERT_NEAR(f[gen::kAlphaRate], -(r / inertia) * pt.u[0] * std::sin(pt.u[1]), 1e-12);
    pt.u[gen::kNozzle] = -pt.u[gen::kNozzle];
    ASSERT_GT(continuous_dynamics(pt.s, pt.u, pt.p)[gen::kAlphaRate], 0.0);
  }
}

TEST(ModelPhysics, DisturbanceAddsItsAccelerations) {
  std::mt19937_64 rng(23);
  for (int n = 0; n < 50; ++n) {
    const EvalPoint pt = random_point(rng);
    ModelParams<double> nominal = pt.p;
    nominal.tail<kNd>().setZero();
    const State<double> diff = continuous_dynamics(pt.s, pt.u, pt.p) - continuous_dynamics(pt.s, pt.u, nominal);
    EXPECT_NEAR(diff[gen::kVx], pt.p[gen::kDisturbanceX], 1e-12);
    EXPECT_NEAR(diff[gen::kVy], pt.p[gen::kDisturbanceY], 1e-12);
    EXPECT_NEAR(diff[gen::kAlphaRate], pt.p[gen::kDisturbanceAlpha], 1e-12);
    EXPECT_EQ(diff.head<3>(), (Eigen::Vector3d::Zero()));
  }
}

TEST(ModelPhysics, TiltRightWithThrustAcceleratesToPositiveX) {
  State<double> s;
  s << 0.0, 500.0, 0.3, 0.0, 0.0, 0.0;
  Input<double> u;
  u << 400.0, 0.0;
  const State<double> f = continuous_dynamics(s, u, kP);
  EXPECT_GT(f[gen::kVx], 0.0);
  EXPECT_DOUBLE_EQ(f[gen::kVx], 400.0 / kRef.mass * std::sin(0.3));
  EXPECT_DOUBLE_EQ(f[gen::kVy], 400.0 / kRef.mass * std::cos(0.3) - kRef.gravity);
  EXPECT_EQ(f[gen::kAlphaRate], 0.0);
  const State<double> s1 = rk4_step<1>(s, u, kP, 0.5);
  EXPECT_GT(s1[gen::kX], 0.0);
  EXPECT_GT(s1[gen::kVx], 0.0);
  s[gen::kAlpha] = -0.3;
  EXPECT_LT(continuous_dynamics(s, u, kP)[gen::kVx], 0.0);
}

TEST(ModelPhysics, KinematicRowsAreVelocities) {
  std::mt19937_64 rng(4);
  const EvalPoint pt = random_point(rng);
  const State<double> f = continuous_dynamics(pt.s, pt.u, pt.p);
  EXPECT_EQ(f[gen::kX], pt.s[gen::kVx]);
  EXPECT_EQ(f[gen::kY], pt.s[gen::kVy]);
  EXPECT_EQ(f[gen::kAlpha], pt.s[gen::kAlphaRate]);
}

TEST(ModelVehicleParams, ReferenceVehicleComesFromTheMissionFile) {
  static_assert(reference_vehicle<double>().mass == gen::kVehicle.mass, "constexpr defaults");
  EXPECT_EQ(kRef.mass, gen::kVehicle.mass);
  EXPECT_EQ(kRef.length, gen::kVehicle.length);
  EXPECT_EQ(kRef.width, gen::kVehicle.width);
  EXPECT_EQ(kRef.gravity, gen::kVehicle.gravity);
  EXPECT_EQ(kRef.thrust_min, gen::kVehicle.thrust_min);
  EXPECT_EQ(kRef.thrust_max, gen::kVehicle.thrust_max);
  EXPECT_EQ(kRef.nozzle_max, gen::kVehicle.nozzle_max);
  EXPECT_EQ(reference_vehicle<float>().gravity, static_cast<float>(gen::kVehicle.gravity));
  EXPECT_EQ(validate(kRef), VehicleParamsStatus::kOk);
  EXPECT_STREQ(gen::kMissionName, "reference");
  EXPECT_EQ(std::strlen(gen::kInputHash), 64u);
}

TEST(ModelVehicleParams, ModelParametersInGeneratedOrderAndDerivedQuantities) {
  EXPECT_EQ(kP[gen::kMass], kRef.mass);
  EXPECT_EQ(kP[gen::kLength], kRef.length);
  EXPECT_EQ(kP[gen::kGravity], kRef.gravity);
  EXPECT_DOUBLE_EQ(nozzle_arm(kRef), kRef.length / 2.0);
  EXPECT_DOUBLE_EQ(moment_of_inertia(kRef), kRef.mass * kRef.length * kRef.length / 12.0);
  VehicleParams<double> v = kRef;
  v.mass = 12.0;
  v.length = 4.0;
  EXPECT_DOUBLE_EQ(nozzle_arm(v), 2.0);
  EXPECT_DOUBLE_EQ(moment_of_inertia(v), 16.0);
}

TEST(ModelVehicleParams, ValidateRejectsBadDescriptions) {
  EXPECT_EQ(validate(kRef), VehicleParamsStatus::kOk);
  VehicleParams<double> v = kRef;
  v.mass = 0.0;
  EXPECT_EQ(validate(v), VehicleParamsStatus::kBadMass);
  v = kRef;
  v.length = std::nan("");
  EXPECT_EQ(validate(v), VehicleParamsStatus::kNonFinite);
  v = kRef;
  v.thrust_max = v.thrust_min;
  EXPECT_EQ(validate(v), VehicleParamsStatus::kBadThrustBounds);
  v = kRef;
  v.nozzle_max = 2.0;
  EXPECT_EQ(validate(v), VehicleParamsStatus::kBadNozzleBound);
  EXPECT_STREQ(to_string(VehicleParamsStatus::kBadNozzleBound), "bad_nozzle_bound");
  EXPECT_STREQ(to_string(VehicleParamsStatus::kOk), "ok");
}

TEST(ModelLowestPoint, UprightIsTheCentreOfMassHeight) {
  State<double> s = State<double>::Zero();
  s[gen::kY] = 3.25;
  EXPECT_DOUBLE_EQ(lowest_point_height(s, kRef), 3.25);
  s[gen::kY] = 0.0;
  EXPECT_DOUBLE_EQ(lowest_point_height(s, kRef), 0.0);  // touchdown
}

TEST(ModelLowestPoint, MatchesTheLowerBaseCorner) {
  // Corners in the body frame at (+-w/2, -L/2) from the centre of mass; the body "up" axis is
  // (sin a, cos a) and "right" axis (cos a, -sin a) in the world (alpha clockwise).
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> angle(-1.5707963267948966, 1.5707963267948966);
  std::uniform_real_distribution<double> height(-5.0, 50.0);
  for (int n = 0; n < 500; ++n) {
    State<double> s = State<double>::Zero();
    s[gen::kAlpha] = angle(rng);
    s[gen::kY] = height(rng);
    const double a = s[gen::kAlpha];
    const double y_com = s[gen::kY] + 0.5 * kRef.length;  // world height of the centre of mass
    const double corner_left = y_com - 0.5 * kRef.length * std::cos(a) + 0.5 * kRef.width * std::sin(a);
    const double corner_right = y_com - 0.5 * kRef.length * std::cos(a) - 0.5 * kRef.width * std::sin(a);
    ASSERT_NEAR(lowest_point_height(s, kRef), std::min(corner_left, corner_right), 1e-12);
  }
  // Symmetric in alpha; a side-down body lies at y + L/2 - w/2.
  State<double> s = State<double>::Zero();
  s[gen::kAlpha] = 0.4;
  const double plus = lowest_point_height(s, kRef);
  s[gen::kAlpha] = -0.4;
  EXPECT_DOUBLE_EQ(lowest_point_height(s, kRef), plus);
  s[gen::kAlpha] = 1.5707963267948966;
  EXPECT_NEAR(lowest_point_height(s, kRef), 0.5 * kRef.length - 0.5 * kRef.width, 1e-12);
}

}  // namespace
}  // namespace rocket::model::test
