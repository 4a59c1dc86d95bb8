// The condensing solvers (partial_condensing.hpp, full_condensing.hpp + dense_ipm.hpp) run without
// touching the heap (same counting hooks as test_alloc.cpp: Eigen's runtime malloc check armed,
// operator new and the malloc family counted via the linker's --wrap); and both work in float.
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "firmware/qp/full_condensing.hpp"
#include "firmware/qp/partial_condensing.hpp"
#include "tests/qp/condensing_test_util.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" {
void* __real_malloc(std::size_t n);
void* __real_calloc(std::size_t n, std::size_t m);
void* __real_realloc(void* p, std::size_t n);
void* __wrap_malloc(std::size_t n) {
  ++g_allocations;
  return __real_malloc(n);
}
void* __wrap_calloc(std::size_t n, std::size_t m) {
  ++g_allocations;
  return __real_calloc(n, m);
}
void* __wrap_realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __real_realloc(p, n);
}
}

namespace {
[[gnu::noinline]] void* counted_new(std::size_t n) {
  ++g_allocations;
  if (void* p = __real_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

namespace rocket::qp::test {
namespace {

// Runs f with the heap forbidden and returns the number of allocations it made.
template <typename F>
long allocations_during(F&& f) {
  const long before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  f();
  Eigen::internal::set_is_malloc_allowed(true);
  return g_allocations.load() - before;
}

TEST(QpCondensingAlloc, CountingHookSeesHeapUse) {
  const long before = g_allocations.load();
  auto p = std::make_unique<int>(3);
  void* volatile m = std::malloc(64);
  std::free(m);
  EXPECT_GE(g_allocations.load() - before, 2);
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
