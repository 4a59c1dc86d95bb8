// Partial condensing (host_sim/qp_condensing/partial_condensing.hpp): the block QP's layout (block size
// one is the stage QP, rows and soft flags of larger blocks) and the rejection of invalid data. Split from
// test_condensing.cpp to keep each translation unit's compile time down (docs/ci-time.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>

#include "host_sim/qp_condensing/partial_condensing.hpp"
#include "tests/qp/condensing_test_util.hpp"

namespace rocket::qp {
namespace {

using namespace condensing_test;  // NOLINT

// NB = 1: the block QP is the stage QP itself.
TEST(QpPartialCondensing, BlockSizeOneIsIdentity) {
  const Data d = mixed_problem(921u);
  using C = PartialCondenser<double, Dims, 1>;
  static_assert(std::is_same<C::BlockDims, Dims>::value, "NB = 1 keeps the dims");
  auto c = std::make_unique<C>();
  auto b = std::make_unique<Data>();
  ASSERT_TRUE(c->condense(d, *b));
  for (std::size_t k = 0; k <= static_cast<std::size_t>(kN); ++k) {
    if (k < static_cast<std::size_t>(kN)) {
      EXPECT_EQ(b->A[k], d.A[k]);
      EXPECT_EQ(b->B[k], d.B[k]);
      EXPECT_EQ(b->b[k], d.b[k]);
      EXPECT_EQ(b->R[k], d.R[k]);
      EXPECT_EQ(b->S[k], d.S[k]);
      EXPECT_EQ(b->r[k], d.r[k]);
      EXPECT_EQ(b->D[k], d.D[k]);
      EXPECT_EQ(b->lbu[k], d.lbu[k]);
      EXPECT_EQ(b->ubu[k], d.ubu[k]);
    }
    EXPECT_EQ(b->Q[k], d.Q[k]);
    EXPECT_EQ(b->q[k], d.q[k]);
    EXPECT_EQ(b->C[k], d.C[k]);
    EXPECT_EQ(b->lg[k], d.lg[k]);
    EXPECT_EQ(b->ug[k], d.ug[k]);
    if (k > 0) {
      EXPECT_EQ(b->lbx[k], d.lbx[k]);
      EXPECT_EQ(b->ubx[k], d.ubx[k]);
    }
    EXPECT_EQ(b->Zl_g[k], d.Zl_g[k]);
    EXPECT_EQ(b->zu_bx[k], d.zu_bx[k]);
  }
  EXPECT_EQ(b->soft_bx, d.soft_bx);
  EXPECT_EQ(b->soft_g, d.soft_g);
  EXPECT_EQ(b->idxbx, d.idxbx);
  // solution round trip: condense_solution then expand reproduces the stage solution
  test::Solver<Dims> ref;
  ASSERT_EQ(ref.solve(d, tight_settings()), QpStatus::Solved);
  auto bs = std::make_unique<Sol>();
  c->condense_solution(*ref.sol, *bs);
  auto back = std::make_unique<Sol>();
  c->expand(d, *bs, *back);
  expect_same_solution(*back, *ref.sol);
}

// Block sizes 2 and 5: the block data has the documented layout (block state bounds from the
// block's first stage, in-block state bounds as general rows with shifted bounds, soft flags).
TEST(QpPartialCondensing, BlockLayoutAndSoftFlags) {
  const Data d = mixed_problem(931u);
  using C = PartialCondenser<double, Dims, 5>;
  using BD = C::BlockDims;
  static_assert(BD::horizon == 4 && BD::nu == 10 && BD::nbx == 2 && BD::ng == 5 * 2 + 4 * 2, "block dims");
  auto c = std::make_unique<C>();
  auto b = std::make_unique<OcpQpData<double, BD>>();
  ASSERT_TRUE(c->condense(d, *b));
  for (int j = 0; j < 5; ++j) {
    EXPECT_EQ(b->soft_g[static_cast<std::size_t>(2 * j)], true);
    EXPECT_EQ(b->soft_g[static_cast<std::size_t>(2 * j + 1)], false);
  }
  for (int j = 1; j < 5; ++j) {
    EXPECT_EQ(b->soft_g[static_cast<std::size_t>(10 + 2 * (j - 1))], true);
    EXPECT_EQ(b->soft_g[static_cast<std::size_t>(10 + 2 * (j - 1) + 1)], false);
  }
  EXPECT_EQ(b->lbx[1], d.lbx[5]);
  EXPECT_EQ(b->lbx[4], d.lbx[20]);
  // the hard general row with lg = -inf keeps its absent side
  EXPECT_TRUE(std::isinf(b->lg[2](1)));
  // terminal general rows beyond NG are absent
  for (int i = 2; i < BD::ng; ++i) {
    EXPECT_TRUE(std::isinf(b->lg[4](i)) && std::isinf(b->ug[4](i)));
    EXPECT_EQ(b->C[4].row(i).norm(), 0.0);
  }
  // block dynamics = 5 stages of the stage dynamics, for an arbitrary point
  Eigen::Vector4d x = Eigen::Vector4d::Constant(0.3);
  Eigen::Matrix<double, 10, 1> U;
  for (int i = 0; i < 10; ++i) U(i) = 0.1 * i - 0.4;
  Eigen::Vector4d xs = x;
  for (int j = 0; j < 5; ++j) xs = d.A[5 + static_cast<std::size_t>(j)] * xs + d.B[5 + static_cast<std::size_t>(j)] * U.segment<2>(2 * j) + d.b[5 + static_cast<std::size_t>(j)];
  const Eigen::Vector4d xb = b->A[1] * x + b->B[1] * U + b->b[1];
  EXPECT_LT((xb - xs).lpNorm<Eigen::Infinity>(), 1e-12 * std::max(1.0, xs.lpNorm<Eigen::Infinity>()));
}

TEST(QpPartialCondensing, InvalidInputIsRejected) {
  Data d = mixed_problem(941u);
  auto pc = std::make_unique<PartialCondensingQpSolver<double, Dims, 4>>();
  auto sol = std::make_unique<Sol>();
  d.idxbx[1] = 7;  // out of range
  EXPECT_EQ(test::compiled_solve(*pc, d, tight_settings(), *sol), QpStatus::InvalidInput);
  EXPECT_EQ(sol->iterations, 0);
  d = mixed_problem(941u);
  d.lbx[6](1) = 5.0;  // lb > ub on a hard in-block state bound (becomes a hard general row)
  EXPECT_EQ(test::compiled_solve(*pc, d, tight_settings(), *sol), QpStatus::InvalidInput);
  d = mixed_problem(941u);
  d.A[3](0, 0) = test::kNaN;
  EXPECT_EQ(test::compiled_solve(*pc, d, tight_settings(), *sol), QpStatus::InvalidInput);
}

}  // namespace
}  // namespace rocket::qp
