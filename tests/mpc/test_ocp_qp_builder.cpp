// Constant QP terms of the landing formulation (firmware/mpc/ocp_qp_builder.hpp): the input bounds and
// the glide-slope, lateral-speed and braking rows.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/ocp_qp_builder.hpp"

namespace rocket::mpc {
namespace {

using Dims = LandingOcpDims;
using QpData = qp::OcpQpData<double, Dims::Qp>;

// Thrust bounds of every stage's input (stages 0..N-1).
void expect_thrust_bounds(const QpData& d, double lo, double hi) {
  for (int k = 0; k < Dims::horizon; ++k) {
    const auto sk = static_cast<std::size_t>(k);
    EXPECT_EQ(d.lbu[sk][gen::kThrust], lo) << "stage " << k;
    EXPECT_EQ(d.ubu[sk][gen::kThrust], hi) << "stage " << k;
  }
}

TEST(OcpQpBuilder, ThrustFloorBoundsThePlanAboveTheVehicleMinimum) {
  OcpConfig<double> c = landing_config<double>();
  ASSERT_GT(c.thrust_floor, c.vehicle.thrust_min) << "the mission's landing formulation sets a floor";
  static QpData d;  // large: not on the stack
  set_constant_terms<double, Dims>(c, d);
  expect_thrust_bounds(d, c.thrust_floor, c.vehicle.thrust_max);

  c.thrust_floor = 0.0;  // no floor: the vehicle's minimum
  c.vehicle.thrust_min = 12.0;
  set_constant_terms<double, Dims>(c, d);
  expect_thrust_bounds(d, 12.0, c.vehicle.thrust_max);

  c.thrust_floor = 2.0 * c.vehicle.thrust_max;  // inconsistent configuration: clamped, bounds stay ordered
  set_constant_terms<double, Dims>(c, d);
  expect_thrust_bounds(d, c.vehicle.thrust_max, c.vehicle.thrust_max);
}

TEST(OcpQpBuilder, GlideSlopeRowsActOnlyWhenTheSlopeIsPositive) {
  OcpConfig<double> c = landing_config<double>();
  static QpData d;
  for (const double slope : {0.0, -0.5, 0.75}) {
    c.glide_slope = slope;
    set_constant_terms<double, Dims>(c, d);
    for (int k = 1; k <= Dims::horizon; ++k) {  // x_0 is data: node 0 carries no row in either case
      const auto sk = static_cast<std::size_t>(k);
      EXPECT_EQ(std::isfinite(d.ug[sk][1]), slope > 0.0) << "slope " << slope << " node " << k;
      EXPECT_EQ(std::isfinite(d.ug[sk][2]), slope > 0.0) << "slope " << slope << " node " << k;
    }
    EXPECT_FALSE(std::isfinite(d.ug[0][1]));
  }
}

// The landing formulation compiled with the lateral-speed rows (5 general rows).
using LateralDims = OcpDims<Dims::horizon, Dims::substeps, kLandingStateBounds, 5>;
using LateralQpData = qp::OcpQpData<double, LateralDims::Qp>;

TEST(OcpQpBuilder, LateralSpeedRowsBoundVxByHeight) {
  OcpConfig<double> c = landing_config<double>();
  c.lateral_speed_gain = 0.25;
  c.lateral_speed_min = 0.03;
  static LateralQpData d;
  set_constant_terms<double, LateralDims>(c, d);
  // At node k the rows read +-vx - gain y <= min: at y = 2 m, |vx| <= 0.53 m/s.
  Eigen::Matrix<double, LateralDims::nx, 1> x = Eigen::Matrix<double, LateralDims::nx, 1>::Zero();
  x[gen::kY] = 2.0;
  for (const double vx : {0.52, -0.52, 0.54, -0.54}) {
    x[gen::kVx] = vx;
    const auto rows = (d.C[5] * x).eval();
    const bool inside = rows[3] <= d.ug[5][3] && rows[4] <= d.ug[5][4];
    EXPECT_EQ(inside, std::fabs(vx) <= 0.53) << "vx " << vx;
  }
  EXPECT_FALSE(std::isfinite(d.ug[0][3])) << "x_0 is data: no row";
  for (int k = 1; k <= LateralDims::horizon; ++k) {  // the other rows as in the 3-row layout
    const auto sk = static_cast<std::size_t>(k);
    EXPECT_EQ(d.lg[sk][0], -c.sink_rate_min) << "node " << k;
    EXPECT_EQ(d.ug[sk][1], c.glide_offset + c.pad_x()) << "node " << k;
  }
  c.lateral_speed_gain = 0.0;  // off
  set_constant_terms<double, LateralDims>(c, d);
  for (int k = 0; k <= LateralDims::horizon; ++k) {
    const auto sk = static_cast<std::size_t>(k);
    EXPECT_FALSE(std::isfinite(d.ug[sk][3]) || std::isfinite(d.ug[sk][4])) << "node " << k;
  }
}

TEST(OcpQpBuilder, LateralSpeedRowsActFromTheirOnset) {
  OcpConfig<double> c = landing_config<double>();
  c.lateral_speed_gain = 0.25;
  c.interval = 0.1;
  static LateralQpData d;
  for (const double onset : {0.0, 0.5, 0.45, 1e3}) {
    c.lateral_speed_onset = onset;
    set_constant_terms<double, LateralDims>(c, d);
    // first node with k h >= onset, never node 0 (x_0 is data): 1, 5, 5 (0.45 s falls between nodes), none
    const int first = onset == 0.0 ? 1 : onset == 1e3 ? LateralDims::horizon + 1 : 5;
    for (int k = 0; k <= LateralDims::horizon; ++k) {
      const auto sk = static_cast<std::size_t>(k);
      EXPECT_EQ(std::isfinite(d.ug[sk][3]), k >= first) << "onset " << onset << " node " << k;
      EXPECT_EQ(std::isfinite(d.ug[sk][4]), k >= first) << "onset " << onset << " node " << k;
      if (k >= 1) EXPECT_EQ(d.lg[sk][0], -c.sink_rate_min) << "the other rows act from node 1: node " << k;
      EXPECT_EQ(d.C[sk](3, gen::kY), -c.lateral_speed_gain) << "the row's coefficients stay: node " << k;
    }
  }
}

// The braking row (6 general rows): vy + gain y >= -min, at y = 100 m with gain 0.13, min 16: vy >= -29 m/s.
using BrakingDims = OcpDims<Dims::horizon, Dims::substeps, kLandingStateBounds, 6>;
using BrakingQpData = qp::OcpQpData<double, BrakingDims::Qp>;

TEST(OcpQpBuilder, BrakingRowBoundsTheSinkRateByHeight) {
  OcpConfig<double> c = landing_config<double>();
  c.braking_gain = 0.13;
  c.braking_min = 16.0;
  c.lateral_speed_onset = 0.0;  // the lateral-speed rows at every node from 1 on
  static BrakingQpData d;
  set_constant_terms<double, BrakingDims>(c, d);
  Eigen::Matrix<double, BrakingDims::nx, 1> x = Eigen::Matrix<double, BrakingDims::nx, 1>::Zero();
  x[gen::kY] = 100.0;
  for (const double vy : {-28.9, -29.1}) {
    x[gen::kVy] = vy;
    const double row = (d.C[5] * x)[5];
    EXPECT_EQ(row >= d.lg[5][5], vy >= -29.0) << "vy " << vy;
  }
  EXPECT_FALSE(std::isfinite(d.lg[0][5])) << "x_0 is data: no row";
  EXPECT_FALSE(std::isfinite(d.ug[5][5])) << "a lower bound only";
  for (int k = 1; k <= BrakingDims::horizon; ++k) {  // the other rows as with 5
    const auto sk = static_cast<std::size_t>(k);
    EXPECT_EQ(d.lg[sk][0], -c.sink_rate_min) << "node " << k;
    EXPECT_EQ(d.ug[sk][3], c.lateral_speed_min) << "node " << k;
  }
  c.braking_gain = 0.0;  // off
  set_constant_terms<double, BrakingDims>(c, d);
  for (int k = 0; k <= BrakingDims::horizon; ++k) {
    EXPECT_FALSE(std::isfinite(d.lg[static_cast<std::size_t>(k)][5])) << "node " << k;
  }
}

TEST(OcpQpBuilder, PaperFormulationHasNoThrustFloor) {
  const OcpConfig<double> c = paper_config<double>();
  EXPECT_EQ(c.thrust_floor, 0.0);
}

}  // namespace
}  // namespace rocket::mpc
