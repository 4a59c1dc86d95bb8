// Riccati recursion (equality-constrained LQ problem) against a dense KKT solve.
#include <gtest/gtest.h>

#include <memory>

#include "firmware/qp/qp_dims.hpp"
#include "firmware/qp/riccati.hpp"
#include "tests/qp/dense_reference.hpp"
#include "tests/qp/qp_test_problems.hpp"

namespace rocket::qp::test {
namespace {

template <typename Dims>
void check_riccati_against_dense(unsigned seed) {
  constexpr int NX = Dims::nx, NU = Dims::nu, NZ = Dims::nz, N = Dims::horizon;
  constexpr std::size_t Ns = static_cast<std::size_t>(N);
  const auto d = random_ocp<Dims>(seed);
  auto ws = std::make_unique<RiccatiWorkspace<double, Dims>>();
  std::array<Eigen::Matrix<double, NZ, 1>, Ns + 1> g, z;
  std::array<Eigen::Matrix<double, NX, 1>, Ns> c, pi;
  riccati_load(d, *ws, g, c);
  EXPECT_EQ(riccati_factorize(*ws, 1e-12), 0);
  riccati_solve(*ws, g, c, d.x0, z, pi);

  const DenseQp qp = build_dense(d);
  Eigen::VectorXd pi_dense;
  const Eigen::VectorXd y = dense_eq_solve(qp, &pi_dense);
  const double yscale = std::max(1.0, y.lpNorm<Eigen::Infinity>());
  const double pscale = std::max(1.0, pi_dense.lpNorm<Eigen::Infinity>());
  double du = 0, dx = 0, dp = 0;
  for (int k = 0; k < N; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    du = std::max(du, (z[kk].template head<NU>() - y.segment(k * NZ, NU)).template lpNorm<Eigen::Infinity>());
    dx = std::max(dx, (z[kk + 1].template tail<NX>() - y.segment(k * NZ + NU, NX)).template lpNorm<Eigen::Infinity>());
    // dense multipliers of (x_{k+1} - A x_k - B u_k = b_k) are the negatives of pi_k
    dp = std::max(dp, (pi[kk] + pi_dense.segment(k * NX, NX)).template lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(du / yscale, 1e-8);
  EXPECT_LT(dx / yscale, 1e-8);
  EXPECT_LT(dp / pscale, 1e-8);
  EXPECT_TRUE((z[0].template tail<NX>() - d.x0).isZero(0.0));
}

TEST(QpRiccati, MatchesDenseKktSmall) { check_riccati_against_dense<OcpQpDims<3, 1, 10, 0, 0>>(11u); }
TEST(QpRiccati, MatchesDenseKktSingleStage) { check_riccati_against_dense<OcpQpDims<4, 3, 1, 0, 0>>(12u); }
TEST(QpRiccati, MatchesDenseKktMoreInputsThanStates) { check_riccati_against_dense<OcpQpDims<2, 4, 20, 0, 0>>(13u); }
TEST(QpRiccati, MatchesDenseKktRocketSize) { check_riccati_against_dense<OcpQpDims<6, 2, 100, 0, 0>>(14u); }

// The gain rollout equals the difference of two solves whose x0 differ (linearity in x0).
TEST(QpRiccati, GainRolloutIsLinearResponseToX0) {
  using Dims = OcpQpDims<4, 2, 30, 0, 0>;
  constexpr std::size_t Ns = 30;
  const auto d = random_ocp<Dims>(21u);
  auto ws = std::make_unique<RiccatiWorkspace<double, Dims>>();
  std::array<Eigen::Matrix<double, 6, 1>, Ns + 1> g, z1, z2;
  std::array<Eigen::Matrix<double, 4, 1>, Ns> c, pi;
  riccati_load(d, *ws, g, c);
  riccati_factorize(*ws, 1e-12);
  const Eigen::Matrix<double, 4, 1> dx0(0.3, -1.0, 0.5, 2.0);
  riccati_solve(*ws, g, c, d.x0, z1, pi);
  riccati_solve(*ws, g, c, (d.x0 + dx0).eval(), z2, pi);
  std::array<Eigen::Matrix<double, 2, 1>, Ns> du;
  std::array<Eigen::Matrix<double, 4, 1>, Ns + 1> dx;
  riccati_gain_rollout(*ws, dx0, du, dx);
  for (std::size_t k = 0; k < Ns; ++k) {
    EXPECT_LT((z2[k].head<2>() - z1[k].head<2>() - du[k]).lpNorm<Eigen::Infinity>(), 1e-10);
    EXPECT_LT((z2[k + 1].tail<4>() - z1[k + 1].tail<4>() - dx[k + 1]).lpNorm<Eigen::Infinity>(), 1e-10);
  }
}

// A singular input Hessian triggers the pivot fallback instead of producing NaN.
TEST(QpRiccati, SingularInputHessianUsesFallback) {
  using Dims = OcpQpDims<2, 2, 5, 0, 0>;
  auto d = random_ocp<Dims>(31u);
  for (auto& Bk : d.B) Bk.col(1).setZero();
  for (auto& Rk : d.R) Rk.setZero();
  for (auto& Sk : d.S) Sk.setZero();
  auto ws = std::make_unique<RiccatiWorkspace<double, Dims>>();
  std::array<Eigen::Matrix<double, 4, 1>, 6> g, z;
  std::array<Eigen::Matrix<double, 2, 1>, 5> c, pi;
  riccati_load(d, *ws, g, c);
  EXPECT_GT(riccati_factorize(*ws, 1e-12), 0);
  riccati_solve(*ws, g, c, d.x0, z, pi);
  for (const auto& zk : z) EXPECT_TRUE(zk.allFinite());
}

}  // namespace
}  // namespace rocket::qp::test
