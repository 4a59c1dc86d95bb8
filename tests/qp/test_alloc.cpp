// Every QP-solver entry point runs without touching the heap: Eigen's runtime malloc check is armed
// and global operator new / malloc / calloc / realloc are counted (malloc family via the linker's
// --wrap; tests/support/alloc_counter.hpp). EIGEN_RUNTIME_NO_MALLOC comes from qp_test_instances, so the
// solvers compiled there carry the check too.
#include <Eigen/Core>

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "firmware/qp/ipm.hpp"
#include "firmware/qp/qp_dims.hpp"
#include "firmware/qp/riccati.hpp"
#include "tests/qp/qp_test_instances.hpp"
#include "tests/qp/qp_test_problems.hpp"
#include "tests/support/alloc_counter.hpp"

namespace rocket::qp::test {
namespace {

using rocket::test::allocation_count;
using rocket::test::allocations_during;

TEST(QpAlloc, CountingHookSeesHeapUse) {
  // the hook itself works (otherwise the zero counts below would prove nothing)
  const long before = allocation_count();
  auto p = std::make_unique<int>(3);
  void* volatile m = std::malloc(64);  // volatile: keep the pair from being optimized away
  std::free(m);
  EXPECT_GE(allocation_count() - before, 2);
  EXPECT_EQ(*p, 3);
}

TEST(QpAlloc, IpmSolveColdWarmAndSensitivityAllocateNothing) {
  using Dims = OcpQpDims<6, 2, 100, 2, 2>;
  const auto d = landing_ocp<Dims>(reference_x0());
  auto ipm = std::make_unique<OcpQpIpm<double, Dims>>();
  auto sol = std::make_unique<OcpQpSolution<double, Dims>>();
  auto du = std::make_unique<std::array<Eigen::Matrix<double, 2, 1>, 100>>();
  auto dx = std::make_unique<std::array<Eigen::Matrix<double, 6, 1>, 101>>();
  auto settings = default_settings<double>();
  ASSERT_EQ(test::compiled_solve(*ipm, d, settings, *sol), QpStatus::Solved);  // first call (may touch anything)

  QpStatus cold = QpStatus::InvalidInput, warm = QpStatus::InvalidInput;
  EXPECT_EQ(allocations_during([&] { cold = test::compiled_solve(*ipm, d, settings, *sol); }), 0);
  EXPECT_EQ(cold, QpStatus::Solved);
  settings.warm_start = true;
  sol->shift();
  EXPECT_EQ(allocations_during([&] { warm = test::compiled_solve(*ipm, d, settings, *sol); }), 0);
  EXPECT_EQ(warm, QpStatus::Solved);
  const Eigen::Matrix<double, 6, 1> dx0 = Eigen::Matrix<double, 6, 1>::Constant(0.1);
  double k00 = 0.0;
  EXPECT_EQ(allocations_during([&] {
              ipm->x0_sensitivity(dx0, *du, *dx);
              k00 = ipm->feedback_gain0()(0, 0);
            }),
            0);
  EXPECT_TRUE(std::isfinite(k00));
  // error paths too
  auto bad = std::make_unique<OcpQpData<double, Dims>>(d);
  bad->A[7](0, 0) = std::numeric_limits<double>::quiet_NaN();
  QpStatus invalid = QpStatus::Solved;
  EXPECT_EQ(allocations_during([&] { invalid = test::compiled_solve(*ipm, *bad, settings, *sol); }), 0);
  EXPECT_EQ(invalid, QpStatus::InvalidInput);
}

TEST(QpAlloc, FloatSolveAllocatesNothing) {
  using Dims = OcpQpDims<4, 2, 20, 0, 0>;
  auto dd = random_ocp<Dims>(5u);
  auto d = std::make_unique<OcpQpData<float, Dims>>();
  for (std::size_t k = 0; k < 20; ++k) {
    d->A[k] = dd.A[k].cast<float>();
    d->B[k] = dd.B[k].cast<float>();
    d->R[k] = dd.R[k].cast<float>();
    d->S[k] = dd.S[k].cast<float>();
    d->Q[k] = dd.Q[k].cast<float>();
    d->lbu[k].setConstant(-0.3f);
    d->ubu[k].setConstant(0.3f);
  }
  d->Q[20] = dd.Q[20].cast<float>();
  d->x0 = dd.x0.cast<float>();
  auto ipm = std::make_unique<OcpQpIpm<float, Dims>>();
  auto sol = std::make_unique<OcpQpSolution<float, Dims>>();
  const auto settings = default_settings<float>();
  ASSERT_EQ(test::compiled_solve(*ipm, *d, settings, *sol), QpStatus::Solved);
  QpStatus st = QpStatus::InvalidInput;
  EXPECT_EQ(allocations_during([&] { st = test::compiled_solve(*ipm, *d, settings, *sol); }), 0);
  EXPECT_EQ(st, QpStatus::Solved);
}

TEST(QpAlloc, RiccatiAllocatesNothing) {
  using Dims = OcpQpDims<6, 2, 100, 0, 0>;
  const auto d = random_ocp<Dims>(7u);
  auto ws = std::make_unique<RiccatiWorkspace<double, Dims>>();
  auto g = std::make_unique<std::array<Eigen::Matrix<double, 8, 1>, 101>>();
  auto z = std::make_unique<std::array<Eigen::Matrix<double, 8, 1>, 101>>();
  auto c = std::make_unique<std::array<Eigen::Matrix<double, 6, 1>, 100>>();
  auto pi = std::make_unique<std::array<Eigen::Matrix<double, 6, 1>, 100>>();
  EXPECT_EQ(allocations_during([&] {
              riccati_load(d, *ws, *g, *c);
              riccati_factorize(*ws, 1e-12);
              riccati_solve(*ws, *g, *c, d.x0, *z, *pi);
            }),
            0);
  EXPECT_TRUE((*z)[100].allFinite());
}

}  // namespace
}  // namespace rocket::qp::test
