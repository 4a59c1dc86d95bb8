#pragma once
// Deterministic QP instances for the QP-solver tests and the timing executable:
// random stage-structured QPs (fixed seeds) and a linearized planar-rocket landing QP.

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

#include "firmware/qp/qp_data.hpp"

namespace rocket::qp::test {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Random strictly convex stage costs, mildly unstable dynamics, random x0, no inequalities.
template <typename Dims>
OcpQpData<double, Dims> random_ocp(unsigned seed) {
  constexpr int NX = Dims::nx, NU = Dims::nu, NZ = NX + NU;
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  auto randn = [&](int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = nd(gen);
    return M;
  };
  OcpQpData<double, Dims> d;
  for (std::size_t k = 0; k <= Ns; ++k) {
    const Eigen::MatrixXd W = randn(NZ, NZ);
    const Eigen::MatrixXd H = W * W.transpose() / NZ + 0.2 * Eigen::MatrixXd::Identity(NZ, NZ);
    d.Q[k] = H.bottomRightCorner(NX, NX);
    d.q[k] = randn(NX, 1);
    if (k < Ns) {
      d.R[k] = H.topLeftCorner(NU, NU);
      d.S[k] = H.topRightCorner(NU, NX);
      d.r[k] = randn(NU, 1);
      d.A[k] = Eigen::MatrixXd::Identity(NX, NX) + 0.15 * randn(NX, NX);
      d.B[k] = 0.5 * randn(NX, NU);
      d.b[k] = 0.1 * randn(NX, 1);
    }
  }
  d.x0 = 2.0 * randn(NX, 1);
  return d;
}

// Adds generic general-constraint matrices C_k, D_k (random, unit-ish rows) without bounds.
template <typename Dims>
void random_general_rows(OcpQpData<double, Dims>& d, unsigned seed) {
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  for (std::size_t k = 0; k <= Ns; ++k) {
    for (int i = 0; i < Dims::ng; ++i) {
      for (int j = 0; j < Dims::nx; ++j) d.C[k](i, j) = 0.5 * nd(gen);
      if (k < Ns)
        for (int j = 0; j < Dims::nu; ++j) d.D[k](i, j) = 0.5 * nd(gen);
    }
  }
}

// Exact zero-order-hold discretization of x' = Ac x + Bc u + cc over h (augmented exponential).
inline void discretize(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Bc, const Eigen::VectorXd& cc, double h,
                       Eigen::MatrixXd& A, Eigen::MatrixXd& B, Eigen::VectorXd& c) {
  const int nx = static_cast<int>(Ac.rows()), nu = static_cast<int>(Bc.cols());
  const int n = nx + nu + 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  M.topLeftCorner(nx, nx) = Ac * h;
  M.block(0, nx, nx, nu) = Bc * h;
  M.block(0, nx + nu, nx, 1) = cc * h;
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(n, n), term = Eigen::MatrixXd::Identity(n, n);
  for (int i = 1; i < 30; ++i) {
    term = term * M / i;
    E += term;
  }
  A = E.topLeftCorner(nx, nx);
  B = E.block(0, nx, nx, nu);
  c = E.block(0, nx + nu, nx, 1);
}

// Landing QP of the reference mission (codegen/missions/reference.toml, formulation.landing),
// dynamics linearized about upright hover (F = m g, alpha = theta = 0), h = 0.1 s.
// Dims must be <6, 2, N, 2, 2>: bounds on y (soft, >= 0) and alpha (soft, |alpha| <= 1.1);
// general rows: soft sink-rate limit vy + 0.5 y >= -0.3 and soft glide cone x - y <= 405.
template <typename Dims>
OcpQpData<double, Dims> landing_ocp(const Eigen::Matrix<double, 6, 1>& x0) {
  static_assert(Dims::nx == 6 && Dims::nu == 2 && Dims::nbx == 2 && Dims::ng == 2, "landing dims");
  constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  const double m = 30.0, L = 10.0, g = 9.81, h = 0.1;
  const double r_over_I = (L / 2.0) / (m * L * L / 12.0);
  const double F0 = m * g;
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(6, 6), Bc = Eigen::MatrixXd::Zero(6, 2);
  Eigen::VectorXd cc = Eigen::VectorXd::Zero(6);
  Ac(0, 3) = 1.0;
  Ac(1, 4) = 1.0;
  Ac(2, 5) = 1.0;
  Ac(3, 2) = F0 / m;  // x'' = F/m sin(alpha + theta)
  Bc(3, 1) = F0 / m;
  Bc(4, 0) = 1.0 / m;  // y'' = F/m cos(alpha + theta) - g
  cc(4) = -g;
  Bc(5, 1) = -r_over_I * F0;  // alpha'' = -(r/I) F sin(theta)
  Eigen::MatrixXd A, B;
  Eigen::VectorXd c;
  discretize(Ac, Bc, cc, h, A, B, c);

  Eigen::Matrix<double, 6, 1> qd, qf, xref;
  qd << 1.0, 1.0, 100.0, 10.0, 10.0, 100.0;
  qf << 10.0, 10.0, 1000.0, 100.0, 100.0, 1000.0;
  xref << 400.0, -30.0, 0.0, 0.0, 0.0, 0.0;
  Eigen::Matrix<double, 2, 1> rd, uref;
  rd << 1e-4, 10.0;
  uref << F0, 0.0;

  OcpQpData<double, Dims> d;
  d.idxbx = {1, 2};
  d.soft_bx = {true, true};
  d.soft_g = {true, true};
  for (std::size_t k = 0; k <= Ns; ++k) {
    const Eigen::Matrix<double, 6, 1> qk = (k < Ns) ? qd : qf;
    d.Q[k] = qk.asDiagonal();
    d.q[k] = -(qk.array() * xref.array()).matrix();
    if (k < Ns) {
      d.A[k] = A;
      d.B[k] = B;
      d.b[k] = c;
      d.R[k] = rd.asDiagonal();
      d.r[k] = -(rd.array() * uref.array()).matrix();
      d.lbu[k] << 0.0, -0.4;
      d.ubu[k] << 600.0, 0.4;
    }
    d.lbx[k] << 0.0, -1.1;
    d.ubx[k] << kInf, 1.1;
    d.C[k].setZero();
    d.C[k](0, 1) = 0.5;
    d.C[k](0, 4) = 1.0;
    d.C[k](1, 0) = 1.0;
    d.C[k](1, 1) = -1.0;
    d.lg[k] << -0.3, -kInf;
    d.ug[k] << kInf, 405.0;
    d.Zl_bx[k].setConstant(1e3);
    d.Zu_bx[k].setConstant(1e3);
    d.zl_bx[k].setConstant(1e3);
    d.zu_bx[k].setConstant(1e3);
    d.Zl_g[k].setConstant(1e3);
    d.Zu_g[k].setConstant(1e3);
    d.zl_g[k].setConstant(1e3);
    d.zu_g[k].setConstant(1e3);
  }
  d.x0 = x0;
  return d;
}

inline Eigen::Matrix<double, 6, 1> reference_x0() {
  Eigen::Matrix<double, 6, 1> x0;
  x0 << 100.0, 600.0, 1.04, 0.0, 0.0, 0.0;
  return x0;
}

}  // namespace rocket::qp::test
