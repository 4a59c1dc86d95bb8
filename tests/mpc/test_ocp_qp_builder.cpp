// Constant QP terms of the landing formulation (firmware/mpc/ocp_qp_builder.hpp): the input bounds and
// the glide-slope, lateral-speed and descent-rate rows.
#include <gtest/gtest.h>

#include <array>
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
      if (k >= 1) {
        EXPECT_EQ(d.lg[sk][0], -c.sink_rate_min) << "the other rows act from node 1: node " << k;
      }
      EXPECT_EQ(d.C[sk](3, gen::kY), -c.lateral_speed_gain) << "the row's coefficients stay: node " << k;
    }
  }
}

using Plan = std::array<Eigen::Matrix<double, Dims::nx, 1>, Dims::horizon + 1>;  // states of nodes 0..N
using Inputs = std::array<Eigen::Matrix<double, Dims::nu, 1>, Dims::horizon>;

// Every node above the pad at height y [m], falling at vy [m/s], upright, on 300 N.
void level_plan(const OcpConfig<double>& c, double y, double vy, Plan& x, Inputs& u) {
  for (int k = 0; k <= Dims::horizon; ++k) {
    auto& xk = x[static_cast<std::size_t>(k)];
    xk.setZero();
    xk[gen::kX] = c.pad_x();
    xk[gen::kY] = y;
    xk[gen::kVy] = vy;
    if (k < Dims::horizon) u[static_cast<std::size_t>(k)] << 300.0, 0.0;
  }
}

// What moving node k's vy from the plan's to vy [m/s] adds to the NLP objective beyond the formulation cost (x is
// put back).
double added_descent_penalty(const OcpConfig<double>& c, const QpData& d, Plan& x, const Inputs& u, int k, double vy) {
  const auto sk = static_cast<std::size_t>(k);
  const double vy0 = x[sk][gen::kVy];
  const double J0 = nlp_objective<double, Dims>(c, d, x, u), cost0 = formulation_cost<double, Dims>(c, x, u);
  x[sk][gen::kVy] = vy;
  const double J1 = nlp_objective<double, Dims>(c, d, x, u), cost1 = formulation_cost<double, Dims>(c, x, u);
  x[sk][gen::kVy] = vy0;
  return J1 - J0 - (cost1 - cost0);
}

// The descent-rate row (row 0) with the braking chord vy >= -(0.13 y + 16) and no upper chord: the two pieces
// meet at y* = (16 - sink_rate_min) / (sink_rate_gain - 0.13); the row holds the sink-rate piece below y*, the
// braking chord above, each with its own penalties.
OcpConfig<double> braking_config() {
  OcpConfig<double> c = landing_config<double>();
  c.sink_rate_gain = 0.6;
  c.sink_rate_min = 0.3;
  c.braking_gain = 0.13;
  c.braking_min = 16.0;
  c.braking_upper_gain = 0.0;
  c.braking_upper_min = 0.0;
  c.braking_soft_l1 = 1e3;
  c.braking_soft_l2 = 1e2;
  return c;
}

// Three pieces: the sink rate 0.8 y + 0.3, the chord 0.2 y + 13.8 and the upper chord 0.07 y + 39.8, meeting at
// 22.5 m and 200 m: a concave speed cap, each height held by the lowest.
OcpConfig<double> upper_chord_config() {
  OcpConfig<double> c = braking_config();
  c.sink_rate_gain = 0.8;
  c.braking_gain = 0.2;
  c.braking_min = 13.8;
  c.braking_upper_gain = 0.07;
  c.braking_upper_min = 39.8;
  return c;
}

TEST(OcpQpBuilder, DescentRowHoldsTheLowestOfThreePieces) {
  const OcpConfig<double> c = upper_chord_config();
  const double y_low = (c.braking_min - c.sink_rate_min) / (c.sink_rate_gain - c.braking_gain);  // [m] 22.5
  const double y_high = (c.braking_upper_min - c.braking_min) / (c.braking_gain - c.braking_upper_gain);  // 200
  EXPECT_EQ(descent_piece_at(c, y_low - 1e-6), DescentPiece::SinkRate);
  EXPECT_EQ(descent_piece_at(c, y_low + 1e-6), DescentPiece::Braking);
  EXPECT_EQ(descent_piece_at(c, y_high - 1e-6), DescentPiece::Braking);
  EXPECT_EQ(descent_piece_at(c, y_high + 1e-6), DescentPiece::BrakingUpper);
  EXPECT_EQ(descent_piece_at(c, 1000.0), DescentPiece::BrakingUpper);
  static QpData d;
  set_constant_terms<double, Dims>(c, d);
  set_descent_row<double, Dims>(5, c, 600.0, d);  // at 600 m: vy >= -(0.07 * 600 + 39.8) = -81.8 m/s
  EXPECT_EQ(d.C[5](0, gen::kY), c.braking_upper_gain);
  EXPECT_EQ(d.lg[5][0], -c.braking_upper_min);
  EXPECT_EQ(d.zl_g[5][0], c.braking_soft_l1) << "the chords' penalties";
  EXPECT_EQ(d.Zl_g[5][0], c.braking_soft_l2);
  OcpConfig<double> lower_off = c;
  lower_off.braking_gain = 0.0;
  EXPECT_EQ(descent_piece_at(lower_off, 30.0), DescentPiece::SinkRate) << "24.3 < 41.9 m/s";
  EXPECT_EQ(descent_piece_at(lower_off, 100.0), DescentPiece::BrakingUpper) << "46.8 < 80.3 m/s: the upper chord alone";
}

// The NLP objective penalizes the upper chord at a node whose QP row holds another piece.
TEST(OcpQpBuilder, NlpObjectivePenalizesTheUpperChordAtEveryNode) {
  const OcpConfig<double> c = upper_chord_config();
  static QpData d;
  set_constant_terms<double, Dims>(c, d);
  static Plan x;
  static Inputs u;
  level_plan(c, 600.0, -80.0, x, u);  // every piece holds at 600 m (-480.3, -133.8, -81.8 m/s)
  const double expected = qp::slack_penalty(1.0, c.braking_soft_l1, c.braking_soft_l2);
  // the upper chord violated by 1 m/s at node 6, the QP data holding the sink rate there
  EXPECT_NEAR(added_descent_penalty(c, d, x, u, 6, -82.8), expected, 1e-9 * expected);
}

TEST(OcpQpBuilder, DescentRowHoldsTheTighterPieceAtTheNodesHeight) {
  const OcpConfig<double> c = braking_config();
  const double y_junction = (c.braking_min - c.sink_rate_min) / (c.sink_rate_gain - c.braking_gain);  // [m]
  EXPECT_EQ(descent_piece_at(c, 0.0), DescentPiece::SinkRate);
  EXPECT_EQ(descent_piece_at(c, y_junction - 1e-6), DescentPiece::SinkRate);
  EXPECT_EQ(descent_piece_at(c, y_junction + 1e-6), DescentPiece::Braking);
  EXPECT_EQ(descent_piece_at(c, 600.0), DescentPiece::Braking);
  static QpData d;  // large: not on the stack
  set_constant_terms<double, Dims>(c, d);
  for (int k = 1; k <= Dims::horizon; ++k) {  // no iterate yet: the piece at y = 0
    EXPECT_EQ(d.lg[static_cast<std::size_t>(k)][0], -c.sink_rate_min) << "node " << k;
  }
  set_descent_row<double, Dims>(3, c, 100.0, d);  // at y = 100 m: vy >= -29 m/s, the braking penalties
  Eigen::Matrix<double, Dims::nx, 1> x = Eigen::Matrix<double, Dims::nx, 1>::Zero();
  x[gen::kY] = 100.0;
  for (const double vy : {-28.9, -29.1}) {
    x[gen::kVy] = vy;
    EXPECT_EQ((d.C[3] * x)[0] >= d.lg[3][0], vy >= -29.0) << "vy " << vy;
  }
  EXPECT_EQ(d.zl_g[3][0], c.braking_soft_l1);
  EXPECT_EQ(d.Zl_g[3][0], c.braking_soft_l2);
  EXPECT_EQ(d.zl_g[3][1], c.soft_l1) << "the other rows keep theirs";
  set_descent_row<double, Dims>(3, c, 10.0, d);  // back below the junction: the sink rate's
  EXPECT_EQ(d.lg[3][0], -c.sink_rate_min);
  EXPECT_EQ(d.C[3](0, gen::kY), c.sink_rate_gain);
  EXPECT_EQ(d.zl_g[3][0], c.soft_l1);
  set_descent_row<double, Dims>(0, c, 100.0, d);
  EXPECT_FALSE(std::isfinite(d.lg[0][0])) << "x_0 is data: no row";
  OcpConfig<double> off = c;
  off.braking_gain = 0.0;
  EXPECT_EQ(descent_piece_at(off, 600.0), DescentPiece::SinkRate) << "the chord off: the sink rate everywhere";
}

// The NLP objective penalizes both pieces at every node whatever piece the QP data holds.
TEST(OcpQpBuilder, NlpObjectivePenalizesBothDescentPiecesIndependentlyOfTheData) {
  const OcpConfig<double> c = braking_config();
  static QpData d;
  set_constant_terms<double, Dims>(c, d);
  static Plan x;
  static Inputs u;
  level_plan(c, 100.0, -28.0, x, u);  // both pieces hold at 100 m (-29 and -60.3 m/s)
  const double expected = qp::slack_penalty(1.0, c.braking_soft_l1, c.braking_soft_l2);
  const double added = added_descent_penalty(c, d, x, u, 4, -30.0);  // the braking chord violated by 1 m/s
  EXPECT_NEAR(added, expected, 1e-9 * expected);
  set_descent_row<double, Dims>(4, c, 100.0, d);  // the data's piece does not change it
  EXPECT_DOUBLE_EQ(added_descent_penalty(c, d, x, u, 4, -30.0), added);
}

TEST(OcpQpBuilder, PaperFormulationHasNoThrustFloor) {
  const OcpConfig<double> c = paper_config<double>();
  EXPECT_EQ(c.thrust_floor, 0.0);
}

}  // namespace
}  // namespace rocket::mpc
