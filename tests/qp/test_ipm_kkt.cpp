// IPM: KKT conditions and dense-IPM agreement with active input, state, general and soft constraints; input checks.
#include "tests/qp/ipm_test_util.hpp"

namespace rocket::qp::test {
namespace {

TEST(QpIpm, ActiveInputBounds) {
  using Dims = OcpQpDims<4, 2, 15, 0, 0>;
  auto d = random_ocp<Dims>(201u);
  for (auto& l : d.lbu) l.setConstant(-0.3);
  for (auto& l : d.ubu) l.setConstant(0.2);
  solve_and_check(d, 5);
}

TEST(QpIpm, ActiveOneSidedAndInfiniteInputBounds) {
  using Dims = OcpQpDims<4, 2, 15, 0, 0>;
  auto d = random_ocp<Dims>(202u);
  for (std::size_t k = 0; k < 15; ++k) {
    d.lbu[k] << -0.2, -1e25;  // second lower side absent ("infinite" by magnitude)
    d.ubu[k] << test::kInf, 0.1;
  }
  solve_and_check(d, 5);
}

TEST(QpIpm, ActiveStateBounds) {
  using Dims = OcpQpDims<4, 2, 15, 2, 2>;  // general rows present but unbounded (absent)
  auto d = random_ocp<Dims>(301u);
  d.idxbx = {0, 2};
  d.x0.setConstant(0.2);
  for (std::size_t k = 0; k <= 15; ++k) {
    d.lbx[k] << -0.5, -0.4;
    d.ubx[k] << 0.5, 0.3;
  }
  solve_and_check(d, 5);
}

TEST(QpIpm, ActiveGeneralConstraints) {
  using Dims = OcpQpDims<4, 2, 15, 2, 2>;  // state bounds absent
  auto d = random_ocp<Dims>(401u);
  random_general_rows(d, 402u);
  d.x0.setConstant(0.1);
  for (std::size_t k = 0; k <= 15; ++k) {
    d.lg[k].setConstant(-0.4);
    d.ug[k].setConstant(0.3);
  }
  solve_and_check(d, 5);
}

TEST(QpIpm, SoftConstraintsSomeNecessarilyViolated) {
  using Dims = OcpQpDims<4, 2, 15, 2, 2>;
  auto d = random_ocp<Dims>(501u);
  random_general_rows(d, 502u);
  d.idxbx = {0, 3};
  d.soft_bx = {true, true};
  d.soft_g = {true, false};
  d.x0 << 2.0, -1.0, 0.5, 1.5;
  for (auto& l : d.lbu) l.setConstant(-0.5);
  for (auto& l : d.ubu) l.setConstant(0.5);
  for (std::size_t k = 0; k <= 15; ++k) {
    d.lbx[k] << -0.05, -0.1;  // x0 is far outside: the first stages must violate
    d.ubx[k] << 0.05, 0.1;
    d.lg[k] << -0.2, -test::kInf;
    d.ug[k] << 0.2, 4.0;
  }
  set_soft_weights(d, 10.0, 1.0);
  // one stage with only a linear (L1) penalty
  d.Zl_bx[3].setZero();
  d.Zu_bx[3].setZero();
  solve_and_check(d, 5, 3);
}

TEST(QpIpm, AllConstraintTypesLongHorizon) {
  using Dims = OcpQpDims<4, 2, 40, 2, 2>;
  auto d = random_ocp<Dims>(601u);
  random_general_rows(d, 602u);
  d.idxbx = {1, 2};
  d.soft_bx = {false, true};
  d.soft_g = {true, false};
  d.x0 << 1.0, 0.3, -0.2, 0.5;
  for (auto& l : d.lbu) l.setConstant(-0.4);
  for (auto& l : d.ubu) l.setConstant(0.4);
  for (std::size_t k = 0; k <= 40; ++k) {
    d.lbx[k] << -0.6, -0.1;
    d.ubx[k] << 0.6, 0.1;
    d.lg[k] << -0.3, -0.8;
    d.ug[k] << 0.3, 0.8;
  }
  set_soft_weights(d, 5.0, 0.5);
  solve_and_check(d, 10);
}

TEST(QpIpm, InvalidInputIsRejected) {
  using Dims = OcpQpDims<4, 2, 15, 2, 2>;
  auto base = random_ocp<Dims>(701u);
  random_general_rows(base, 702u);
  Solver<Dims> s;
  auto expect_invalid = [&](const OcpQpData<double, Dims>& d, const char* what) {
    EXPECT_EQ(s.solve(d, default_settings<double>()), QpStatus::InvalidInput) << what;
    EXPECT_EQ(s.sol->status, QpStatus::InvalidInput);
  };
  {
    auto d = base;
    d.A[3](1, 2) = kNaN;
    expect_invalid(d, "NaN in A");
  }
  {
    auto d = base;
    d.q[15](0) = kNaN;
    expect_invalid(d, "NaN in q_N");
  }
  {
    auto d = base;
    d.Q[2](0, 0) = test::kInf;
    expect_invalid(d, "Inf in Q");
  }
  {
    auto d = base;
    d.x0(1) = kNaN;
    expect_invalid(d, "NaN in x0");
  }
  {
    auto d = base;
    d.lbu[4](0) = kNaN;
    expect_invalid(d, "NaN bound");
  }
  {
    auto d = base;
    d.lbu[4](1) = 1.0;
    d.ubu[4](1) = 0.5;
    expect_invalid(d, "lbu > ubu");
  }
  {
    auto d = base;
    d.lbx[2](0) = 1.0;
    d.ubx[2](0) = -1.0;
    expect_invalid(d, "lbx > ubx on a hard row");
  }
  {
    auto d = base;
    d.lg[0](1) = test::kInf;
    expect_invalid(d, "lower bound +inf");
  }
  {
    auto d = base;
    d.idxbx[1] = 4;
    expect_invalid(d, "idxbx out of range");
  }
  {
    auto d = base;
    d.soft_g = {true, false};
    d.lg[5](0) = -1.0;
    d.Zl_g[5](0) = -1.0;
    expect_invalid(d, "negative soft weight");
  }
  // the solver is not stuck after rejected inputs
  EXPECT_EQ(s.solve(base, default_settings<double>()), QpStatus::Solved);
  // lb > ub on a soft row is a relaxable (valid) problem
  auto d = base;
  d.soft_bx = {true, false};
  set_soft_weights(d, 1.0, 1.0);
  d.lbx[2](0) = 1.0;
  d.ubx[2](0) = -1.0;
  EXPECT_EQ(s.solve(d, tight_settings()), QpStatus::Solved);
  EXPECT_LT(kkt_errors(d, *s.sol).max(), 1e-8);
}

TEST(QpIpm, OverflowingDataNeverReportsSuccess) {
  using Dims = OcpQpDims<4, 2, 15, 0, 0>;
  auto d = random_ocp<Dims>(801u);
  for (auto& l : d.lbu) l.setConstant(-1.0);
  for (auto& l : d.ubu) l.setConstant(1.0);
  d.Q[5] *= 1e300;
  d.A[2] *= 1e200;
  Solver<Dims> s;
  const QpStatus st = s.solve(d, default_settings<double>());
  EXPECT_TRUE(all_finite(*s.sol)) << to_string(st);  // whatever the status
  if (st == QpStatus::Solved) {
    // Success only if it is one: the independent KKT check of the returned point (finite and small).
    const KktErrors e = kkt_errors(d, *s.sol);
    EXPECT_TRUE(std::isfinite(e.max()) && e.max() < 1e-6) << "reported solved, KKT error " << e.max();
  } else {
    EXPECT_TRUE(st == QpStatus::NonFinite || st == QpStatus::MinStep || st == QpStatus::MaxIterations ||
                st == QpStatus::Infeasible)
        << to_string(st);
  }
}

}  // namespace
}  // namespace rocket::qp::test
