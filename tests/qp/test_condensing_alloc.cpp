// The condensing solvers (partial_condensing.hpp, full_condensing.hpp + dense_ipm.hpp) run without
// touching the heap (tests/support/alloc_counter.hpp: Eigen's runtime malloc check armed,
// operator new and the malloc family counted via the linker's --wrap).
// EIGEN_RUNTIME_NO_MALLOC comes from qp_test_instances, which compiles the solvers run here.
#include <Eigen/Core>

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "host_sim/qp_condensing/full_condensing.hpp"
#include "host_sim/qp_condensing/partial_condensing.hpp"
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
  const long n_cold = allocations_during([&] { cold = test::compiled_solve(*solver, d, s, *sol); });
  sol->shift();
  s.warm_start = true;
  const long n_warm = allocations_during([&] { warm = test::compiled_solve(*solver, d, s, *sol); });
  Data invalid = d;
  invalid.A[2](1, 1) = kNaN;
  const long n_bad = allocations_during([&] { bad = test::compiled_solve(*solver, invalid, s, *sol); });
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

}  // namespace
}  // namespace rocket::qp::test
