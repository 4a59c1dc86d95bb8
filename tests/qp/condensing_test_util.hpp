#pragma once
// Shared problems and comparison of the condensing tests (test_condensing.cpp, test_full_condensing.cpp,
// test_condensing_alloc.cpp); the problems and the conversions at SmallDims are compiled once
// (condensing_test_util.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/qp/ipm_test_util.hpp"
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::condensing_test {

using test::kInf;

// Both solvers are run to 1e-12 (scaled residuals) so that their solutions can be compared to 1e-8:
// at the tests' usual 1e-10 the iterates themselves are only ~5e-8 accurate on these problems.
inline OcpQpSettings<double> tight_settings() {
  auto s = default_settings<double>();
  s.tol_stationarity = s.tol_equality = s.tol_inequality = s.tol_complementarity = 1e-12;
  return s;
}

constexpr int kN = 20;
using Dims = test::SmallDims;
static_assert(Dims::horizon == kN);
using Data = OcpQpData<double, Dims>;
using Sol = OcpQpSolution<double, Dims>;

// Active input bounds, soft state bounds (one row soft, necessarily violated near x0; one hard),
// one soft and one hard general row, an L1-only stage.
Data mixed_problem(unsigned seed);

// Everything soft, tight boxes: many active and violated rows.
Data soft_problem(unsigned seed);

template <typename V>
double max_diff(const V& a, const V& b, double& scale) {
  double m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    m = std::max(m, (a[k] - b[k]).template lpNorm<Eigen::Infinity>());
    scale = std::max(scale, b[k].template lpNorm<Eigen::Infinity>());
  }
  return m;
}

// Primal entries to 1e-8 absolute, multipliers to 1e-8 relative to max(1, largest multiplier).
template <typename SolT>
void expect_same_solution(const SolT& s, const SolT& ref) {
  double ps = 1.0, ds = 1.0;
  const double dx = max_diff(s.x, ref.x, ps), du = max_diff(s.u, ref.u, ps);
  const double dsl = std::max({max_diff(s.sl_bx, ref.sl_bx, ps), max_diff(s.su_bx, ref.su_bx, ps),
                               max_diff(s.sl_g, ref.sl_g, ps), max_diff(s.su_g, ref.su_g, ps)});
  const double dpi = max_diff(s.pi, ref.pi, ds);
  const double dlam = std::max({max_diff(s.lam_lbu, ref.lam_lbu, ds), max_diff(s.lam_ubu, ref.lam_ubu, ds),
                                max_diff(s.lam_lbx, ref.lam_lbx, ds), max_diff(s.lam_ubx, ref.lam_ubx, ds),
                                max_diff(s.lam_lg, ref.lam_lg, ds), max_diff(s.lam_ug, ref.lam_ug, ds)});
  EXPECT_LT(dx, 1e-8);
  EXPECT_LT(du, 1e-8);
  EXPECT_LT(dsl, 1e-8);
  EXPECT_LT(dpi / ds, 1e-8);
  EXPECT_LT(dlam / ds, 1e-8);
  EXPECT_NEAR(s.objective, ref.objective, 1e-8 * std::max(1.0, std::fabs(ref.objective)));
}

}  // namespace rocket::qp::condensing_test

namespace rocket::qp::test {
extern template OcpQpData<float, SmallDims> to_float<SmallDims>(const OcpQpData<double, SmallDims>&);
extern template KktErrors kkt_errors<SmallDims>(const OcpQpData<double, SmallDims>&,
                                                const OcpQpSolution<double, SmallDims>&);
}  // namespace rocket::qp::test
