// The SQP's KKT test (mpc/ocp_kkt.hpp) at a soft side: a violation the slack explains, one at the kink of the
// exact penalty left at round-off, and one nothing explains.
#include <gtest/gtest.h>

#include <array>

#include "firmware/mpc/ocp_kkt.hpp"
#include "firmware/qp/qp_dims.hpp"

namespace rocket::mpc {
namespace {

using T = double;

// One interval, one state with a soft lower bound x_1 >= 0, one input, no general rows.
struct OneSideDims {
  static constexpr int horizon = 1, nx = 1, nu = 1, nbx = 1, ng = 0;
  using Qp = qp::OcpQpDims<nx, nu, horizon, nbx, ng>;
};

constexpr T kL1 = 1e6;  // linear slack weight, as the landing rows' soft_l1
constexpr T kL2 = 1e2;  // quadratic slack weight

// The KKT residual at x_1 = -violation with multiplier lam on the side; the cost gradient q_1 = lam makes
// the stationarity exact, so what remains is the side's own terms.
KktResidual<T> residual_at(T violation, T lam) {
  qp::OcpQpData<T, OneSideDims::Qp> d;
  d.soft_bx[0] = true;
  d.lbx[1][0] = 0.0;
  d.zl_bx[1][0] = kL1;
  d.Zl_bx[1][0] = kL2;
  d.q[1][0] = lam;
  std::array<Eigen::Matrix<T, 1, 1>, 2> x{};
  x[0].setZero();
  x[1].setConstant(-violation);
  std::array<Eigen::Matrix<T, 1, 1>, 1> u{};
  u[0].setZero();
  std::array<Eigen::Matrix<T, 1, 1>, 1> defects{};
  defects[0].setZero();
  qp::OcpQpSolution<T, OneSideDims::Qp> m;
  m.lam_lbx[1][0] = lam;
  return ocp_kkt_residual<T, OneSideDims>(d, x, u, defects, m);
}

TEST(OcpKkt, SlackTakesAViolationItsMultiplierPaysFor) {
  // lam = l1 + l2 v: the slack holds v at its stationary point; nothing is left over.
  const T v = 0.5;
  const KktResidual<T> r = residual_at(v, kL1 + kL2 * v);
  EXPECT_LE(r.max(), 1e-14) << "stat " << r.stationarity << " ineq " << r.inequality << " comp " << r.complementarity;
  EXPECT_EQ(soft_side_test_slack(v, kL1 + kL2 * v, kL1, kL2), v);
}

TEST(OcpKkt, RoundOffViolationAtTheKinkIsAViolationNotASlack) {
  // A plan pressed against the side (v at round-off) with lam < l1: as a slack, complementarity
  // (l1 - lam) v = 7e-4; as a violation, v. The test must see v (Ipopt's solutions sit there).
  const T v = 7.27e-10, lam = 30.8;
  EXPECT_EQ(soft_side_test_slack(v, lam, kL1, kL2), 0.0);
  const KktResidual<T> r = residual_at(v, lam);
  EXPECT_LE(r.max(), 1e-8) << "ineq " << r.inequality << " comp " << r.complementarity;
  EXPECT_NEAR(r.inequality, v, 1e-15);
}

TEST(OcpKkt, ViolationNothingExplainsFails) {
  // v = 0.5 with lam = 30: neither the slack (its stationarity would need lam = l1 + l2 v) nor round-off.
  const KktResidual<T> r = residual_at(0.5, 30.0);
  EXPECT_GE(r.max(), 0.1) << "ineq " << r.inequality << " comp " << r.complementarity;
}

}  // namespace
}  // namespace rocket::mpc
