// Partial and full condensing in float (host_sim/qp_condensing/): close to the double stage-wise solution.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "host_sim/qp_condensing/full_condensing.hpp"
#include "host_sim/qp_condensing/partial_condensing.hpp"
#include "tests/qp/condensing_test_util.hpp"

namespace rocket::qp::test {
namespace {

using namespace rocket::qp::condensing_test;  // NOLINT

// float instantiations solve the same problem (float tolerances) close to the double solution.
TEST(QpCondensingFloat, PartialAndFullCondensingInFloat) {
  const Data d = soft_problem(971u);
  const auto f = to_float(d);
  test::Solver<Dims> ref;
  ASSERT_EQ(ref.solve(d, tight_settings()), QpStatus::Solved);
  auto pc = std::make_unique<PartialCondensingQpSolver<float, Dims, 5>>();
  auto fc = std::make_unique<FullCondensingQpSolver<float, Dims>>();
  auto sw = std::make_unique<OcpQpIpm<float, Dims>>();
  auto sp = std::make_unique<OcpQpSolution<float, Dims>>();
  auto sf = std::make_unique<OcpQpSolution<float, Dims>>();
  auto ss = std::make_unique<OcpQpSolution<float, Dims>>();
  EXPECT_EQ(test::compiled_solve(*pc, f, default_settings<float>(), *sp), QpStatus::Solved);
  EXPECT_EQ(test::compiled_solve(*fc, f, default_settings<float>(), *sf), QpStatus::Solved);
  EXPECT_EQ(test::compiled_solve(*sw, f, default_settings<float>(), *ss), QpStatus::Solved);
  double ep = 0.0, ef = 0.0, es = 0.0, scale = 1.0;
  for (std::size_t k = 0; k < ref.sol->u.size(); ++k) {
    ep = std::max(ep, (sp->u[k].cast<double>() - ref.sol->u[k]).lpNorm<Eigen::Infinity>());
    ef = std::max(ef, (sf->u[k].cast<double>() - ref.sol->u[k]).lpNorm<Eigen::Infinity>());
    es = std::max(es, (ss->u[k].cast<double>() - ref.sol->u[k]).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, ref.sol->u[k].lpNorm<Eigen::Infinity>());
  }
  std::printf("float: partial %.2e, full %.2e, stage-wise %.2e relative deviation from double\n", ep / scale,
              ef / scale, es / scale);
  // Partial condensing is as accurate in float as the stage-wise float IPM on the same problem: both stop at
  // default_settings<float>()'s residuals, and the condensed blocks are short (5 stages). The factor 3 is the
  // margin over the spread of the ratio (over soft_problem seeds 1-60: median 0.50, max 2.27); both errors are
  // the stopping tolerance's, around 1e-4 relative, not the data's rounding.
  EXPECT_LT(ep, 3.0 * es);
  EXPECT_LT(ep / scale, 1e-3);
  // Full condensing loses accuracy in float: the condensed Hessian and rows accumulate products of
  // up to N dynamics matrices, and the Newton matrix is much worse conditioned than the stage-wise
  // one. Measured 1.7e-3 relative here (vs 2-3e-4 stage-wise / partial); docs/condensing.md.
  EXPECT_LT(ef / scale, 5e-3);
}

}  // namespace
}  // namespace rocket::qp::test
