// Partial condensing (host_sim/qp_condensing/partial_condensing.hpp): the block QP solved by the IPM
// and expanded back gives the stage-wise solution of OcpQpIpm (primal, slacks and all multipliers).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "host_sim/qp_condensing/partial_condensing.hpp"
#include "tests/qp/condensing_test_util.hpp"

namespace rocket::qp {
namespace {

using namespace condensing_test;  // NOLINT

template <int NB>
void check_against_stagewise(const Data& d, int min_active, int min_violated_soft) {
  SCOPED_TRACE(testing::Message() << "NB = " << NB);
  test::Solver<Dims> ref;
  ASSERT_EQ(ref.solve(d, tight_settings()), QpStatus::Solved);
  auto pc = std::make_unique<PartialCondensingQpSolver<double, Dims, NB>>();
  auto sol = std::make_unique<Sol>();
  ASSERT_EQ(test::compiled_solve(*pc, d, tight_settings(), *sol), QpStatus::Solved);
  EXPECT_EQ(sol->status, QpStatus::Solved);
  EXPECT_GT(sol->iterations, 0);
  expect_same_solution(*sol, *ref.sol);
  // the expanded solution satisfies the KKT conditions of the stage QP (independent checker)
  const test::KktErrors e = test::kkt_errors(d, *sol);
  EXPECT_LT(e.max(), 1e-8);
  EXPECT_GE(e.active, min_active);
  EXPECT_GE(e.violated_soft, min_violated_soft);

  // warm start from the stage solution: converges to the same point, in no more iterations
  auto s = tight_settings();
  s.warm_start = true;
  auto warm = std::make_unique<Sol>(*ref.sol);
  ASSERT_EQ(test::compiled_solve(*pc, d, s, *warm), QpStatus::Solved);
  expect_same_solution(*warm, *ref.sol);
  EXPECT_LE(warm->iterations, sol->iterations);
}

TEST(QpPartialCondensing, MixedConstraintsMatchStagewise) {
  const Data d = mixed_problem(901u);
  check_against_stagewise<1>(d, 10, 2);
  check_against_stagewise<2>(d, 10, 2);
  check_against_stagewise<4>(d, 10, 2);
  check_against_stagewise<5>(d, 10, 2);
}

TEST(QpPartialCondensing, SoftConstraintsMatchStagewise) {
  const Data d = soft_problem(911u);
  check_against_stagewise<1>(d, 10, 3);
  check_against_stagewise<2>(d, 10, 3);
  check_against_stagewise<4>(d, 10, 3);
  check_against_stagewise<5>(d, 10, 3);
}

}  // namespace
}  // namespace rocket::qp
