// Full condensing (host_sim/qp_condensing/full_condensing.hpp): the condensed QP's structure and the
// rejection of invalid data. Split from test_full_condensing.cpp to keep each translation unit's compile
// time down (docs/ci-time.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "host_sim/qp_condensing/full_condensing.hpp"
#include "tests/qp/condensing_test_util.hpp"

namespace rocket::qp {
namespace {

using namespace condensing_test;  // NOLINT

TEST(QpFullCondensing, CondensedDataStructure) {
  const Data d = mixed_problem(951u);
  using FC = FullCondenser<double, Dims>;
  auto c = std::make_unique<FC>();
  auto dd = std::make_unique<FC::DenseData>();
  ASSERT_TRUE(c->condense(d, *dd));
  static_assert(FC::NV == 40 && FC::NC == 21 * 2 + 20 * 2, "dense sizes");
  // cost of an input sequence by simulation (no slacks)
  auto cost = [&](const Eigen::Matrix<double, 40, 1>& v) {
    auto s = std::make_unique<Sol>();
    s->x[0] = d.x0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(kN); ++k) {
      s->u[k] = v.segment<2>(2 * static_cast<int>(k));
      s->x[k + 1] = d.A[k] * s->x[k] + d.B[k] * s->u[k] + d.b[k];
    }
    return ocp_qp_objective(d, *s);
  };
  Eigen::Matrix<double, 40, 1> v = Eigen::Matrix<double, 40, 1>::Constant(0.1);
  const double f0 = cost(v);
  double herr = 0.0, gerr = 0.0;
  for (int i = 0; i < 40; i += 7) {
    Eigen::Matrix<double, 40, 1> vi = v;
    vi(i) += 1.0;
    const double fi = cost(vi);
    for (int j = 0; j < 40; j += 5) {
      Eigen::Matrix<double, 40, 1> vj = v, vij = vi;
      vj(j) += 1.0;
      vij(j) += 1.0;
      herr = std::max(herr, std::fabs(cost(vij) - fi - cost(vj) + f0 - dd->H()(i, j)));
    }
    // gradient at v: f(v + e_i) - f(v) = (H v + g)_i + 0.5 H_ii
    const double gi = (dd->H() * v + dd->g)(i) + 0.5 * dd->H()(i, i);
    gerr = std::max(gerr, std::fabs(fi - f0 - gi));
  }
  EXPECT_LT(herr, 1e-9 * std::max(1.0, std::fabs(f0)));
  EXPECT_LT(gerr, 1e-9 * std::max(1.0, std::fabs(f0)));
  for (int r = 0; r < FC::NC; ++r) {
    const int n = dd->len[static_cast<std::size_t>(r)];
    EXPECT_EQ(dd->C().row(r).tail(40 - n).norm(), 0.0);
  }
}

TEST(QpFullCondensing, InvalidInputIsRejected) {
  Data d = mixed_problem(941u);
  auto fc = std::make_unique<FullCondensingQpSolver<double, Dims>>();
  auto sol = std::make_unique<Sol>();
  d.idxbx[1] = 7;
  EXPECT_EQ(test::compiled_solve(*fc, d, tight_settings(), *sol), QpStatus::InvalidInput);
  EXPECT_EQ(sol->iterations, 0);
  d = mixed_problem(941u);
  d.lbx[6](1) = 5.0;  // lb > ub on a hard state bound
  EXPECT_EQ(test::compiled_solve(*fc, d, tight_settings(), *sol), QpStatus::InvalidInput);
  d = mixed_problem(941u);
  d.B[3](0, 0) = test::kNaN;
  EXPECT_EQ(test::compiled_solve(*fc, d, tight_settings(), *sol), QpStatus::InvalidInput);
  d = mixed_problem(941u);
  d.Zl_g[2](0) = -1.0;  // negative soft weight
  EXPECT_EQ(test::compiled_solve(*fc, d, tight_settings(), *sol), QpStatus::InvalidInput);
}

}  // namespace
}  // namespace rocket::qp
