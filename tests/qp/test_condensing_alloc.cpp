// The condensing solvers (partial_condensing.hpp, full_condensing.hpp + dense_ipm.hpp) run without
// touching the heap (tests/support/alloc_counter.hpp: Eigen's runtime malloc check armed,
// operator new and the malloc family counted via the linker's --wrap); and both work in float.
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "firmware/qp/full_condensing.hpp"
#include "firmware/qp/partial_condensing.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/qp/condensing_test_util.hpp"

namespace rocket::qp::test {
namespace {

using rocket::test::allocation_count;
using rocket::test::allocations_during;

TEST(QpCondensingAlloc, CountingHookSeesHeapUse) {
  const long before = allocation_count();
  auto p = std::make_unique<int>(3);
  void* volatile m = std::malloc(64);
  std::free(m);
  EXPECT_GE(allocation_count() - before, 2);
  EXPECT_EQ(*p, 3);
}

using namespace rocket::qp::condensing_test;  // NOLINT

template <typename Solver>
void expect_no_allocations(const Data& d) {
  auto solver = std::make_unique<Solver>();
  auto sol = std::make_unique<Sol>();
  auto s = tight_settings();
  QpStatus cold = QpStatus::InvalidInput, warm = QpStatus::InvalidInput, bad = QpStatus::Solved;
  const long n_cold = allocations_during([&] { cold = solver->solve(d, s, *sol); });
  sol->shift();
  s.warm_start = true;
  const long n_warm = allocations_during([&] { warm = solver->solve(d, s, *sol); });
  Data invalid = d;
  invalid.A[2](1, 1) = kNaN;
  const long n_bad = allocations_during([&] { bad = solver->solve(invalid, s, *sol); });
  EXPECT_EQ(cold, QpStatus::Solved);
  EXPECT_EQ(warm, QpStatus::Solved);
  EXPECT_EQ(bad, QpStatus::InvalidInput);
  EXPECT_EQ(n_cold, 0);
  EXPECT_EQ(n_warm, 0);
  EXPECT_EQ(n_bad, 0);
}

TEST(QpCondensingAlloc, PartialCondensingAllocatesNothing) {
  expect_no_allocations<PartialCondensingQpSolver<double, Dims, 4>>(mixed_problem(961u));
}

TEST(QpCondensingAlloc, FullCondensingAllocatesNothing) {
  expect_no_allocations<FullCondensingQpSolver<double, Dims>>(mixed_problem(961u));
}

// float instantiations solve the same problem (float tolerances) close to the double solution.
TEST(QpCondensingFloat, PartialAndFullCondensingInFloat) {
  const Data d = soft_problem(971u);
  const auto f = to_float(d);
  test::Solver<Dims> ref;
  ASSERT_EQ(ref.solve(d, tight_settings()), QpStatus::Solved);
  auto pc = std::make_unique<PartialCondensingQpSolver<float, Dims, 5>>();
  auto fc = std::make_unique<FullCondensingQpSolver<float, Dims>>();
  auto sp = std::make_unique<OcpQpSolution<float, Dims>>();
  auto sf = std::make_unique<OcpQpSolution<float, Dims>>();
  EXPECT_EQ(pc->solve(f, default_settings<float>(), *sp), QpStatus::Solved);
  EXPECT_EQ(fc->solve(f, default_settings<float>(), *sf), QpStatus::Solved);
  double ep = 0.0, ef = 0.0, scale = 1.0;
  for (std::size_t k = 0; k < ref.sol->u.size(); ++k) {
    ep = std::max(ep, (sp->u[k].cast<double>() - ref.sol->u[k]).lpNorm<Eigen::Infinity>());
    ef = std::max(ef, (sf->u[k].cast<double>() - ref.sol->u[k]).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, ref.sol->u[k].lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(ep / scale, 1e-4);  // as the stage-wise float solver (qp_ipm_misc_test)
  // Full condensing loses accuracy in float: the condensed Hessian and rows accumulate products of
  // up to N dynamics matrices, and the Newton matrix is much worse conditioned than the stage-wise
  // one. Measured 1.7e-3 relative here (vs < 1e-4 stage-wise / partial); docs/condensing.md.
  EXPECT_LT(ef / scale, 5e-3);
}

}  // namespace
}  // namespace rocket::qp::test
