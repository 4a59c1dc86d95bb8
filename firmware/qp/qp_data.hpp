#pragma once
// Problem data of a stage-wise optimal-control QP (x_0 is data, not a variable):
//
//   min  sum_{k=0}^{N-1} [ 0.5 x_k'Q_k x_k + u_k'S_k x_k + 0.5 u_k'R_k u_k + q_k'x_k + r_k'u_k ]
//        + 0.5 x_N'Q_N x_N + q_N'x_N + sum of slack penalties
//   s.t. x_{k+1} = A_k x_k + B_k u_k + b_k                   k = 0..N-1
//        lbu_k <= u_k <= ubu_k                               k = 0..N-1 (hard)
//        lbx_k <= x_k[idxbx] <= ubx_k                        k = 1..N   (index 0 is ignored)
//        lg_k  <= C_k x_k + D_k u_k <= ug_k                  k = 0..N   (D_N does not exist)
//
// Sides with |bound| >= 1e20 (or +-inf) are absent. Rows flagged in soft_bx / soft_g (same for all
// stages) are soft: a lower-side slack s_l >= 0 costs zl's_l + 0.5 s_l'diag(Zl)s_l, upper likewise.

#include <array>
#include <limits>

#include <Eigen/Core>

namespace rocket::qp {

// Bounds with |value| >= this are treated as absent.
template <typename T>
constexpr T kBoundInfinity = T(1e20);

template <typename T, typename Dims>
struct OcpQpData {
  static constexpr int NX = Dims::nx, NU = Dims::nu, N = Dims::horizon, NBX = Dims::nbx,
                       NG = Dims::ng;
  static constexpr std::size_t Ns = static_cast<std::size_t>(N);  // number of intervals
  template <int R>
  using Vec = Eigen::Matrix<T, R, 1>;
  template <int R, int C>
  using Mat = Eigen::Matrix<T, R, C>;

  // Dynamics.
  std::array<Mat<NX, NX>, Ns> A;       // nx x nx, stages 0..N-1
  std::array<Mat<NX, NU>, Ns> B;       // nx x nu
  std::array<Vec<NX>, Ns> b;           // nx

  // Cost.
  std::array<Mat<NX, NX>, Ns + 1> Q;   // nx x nx, stages 0..N (Q_0 only adds a constant)
  std::array<Mat<NU, NX>, Ns> S;       // nu x nx (cross term u'S x)
  std::array<Mat<NU, NU>, Ns> R;       // nu x nu
  std::array<Vec<NX>, Ns + 1> q;       // nx
  std::array<Vec<NU>, Ns> r;           // nu

  // Input bounds (hard), stages 0..N-1.
  std::array<Vec<NU>, Ns> lbu, ubu;

  // State bounds on x_k[idxbx], stages 1..N (entry 0 unused).
  std::array<int, static_cast<std::size_t>(NBX)> idxbx;
  std::array<Vec<NBX>, Ns + 1> lbx, ubx;

  // General constraints lg <= C x + D u <= ug, stages 0..N (at k = 0, C_0 x_0 is a constant).
  std::array<Mat<NG, NX>, Ns + 1> C;   // ng x nx
  std::array<Mat<NG, NU>, Ns> D;       // ng x nu
  std::array<Vec<NG>, Ns + 1> lg, ug;

  // Soft-constraint masks (same for all stages) and per-stage penalty weights (>= 0).
  std::array<bool, static_cast<std::size_t>(NBX)> soft_bx;
  std::array<bool, static_cast<std::size_t>(NG)> soft_g;
  std::array<Vec<NBX>, Ns + 1> Zl_bx, Zu_bx, zl_bx, zu_bx;  // quadratic / linear slack weights
  std::array<Vec<NG>, Ns + 1> Zl_g, Zu_g, zl_g, zu_g;

  Vec<NX> x0;  // initial state (given)

  OcpQpData() { reset(); }

  // Zero cost and dynamics, all bounds absent, nothing soft, idxbx = 0..NBX-1.
  void reset() {
    const T inf = std::numeric_limits<T>::infinity();
    for (std::size_t k = 0; k < Ns; ++k) {
      A[k].setZero();
      B[k].setZero();
      b[k].setZero();
      S[k].setZero();
      R[k].setZero();
      r[k].setZero();
      lbu[k].setConstant(-inf);
      ubu[k].setConstant(inf);
      D[k].setZero();
    }
    for (std::size_t k = 0; k <= Ns; ++k) {
      Q[k].setZero();
      q[k].setZero();
      lbx[k].setConstant(-inf);
      ubx[k].setConstant(inf);
      C[k].setZero();
      lg[k].setConstant(-inf);
      ug[k].setConstant(inf);
      Zl_bx[k].setZero();
      Zu_bx[k].setZero();
      zl_bx[k].setZero();
      zu_bx[k].setZero();
      Zl_g[k].setZero();
      Zu_g[k].setZero();
      zl_g[k].setZero();
      zu_g[k].setZero();
    }
    for (std::size_t i = 0; i < idxbx.size(); ++i) {
      idxbx[i] = static_cast<int>(i);
      soft_bx[i] = false;
    }
    for (std::size_t i = 0; i < soft_g.size(); ++i) soft_g[i] = false;
    x0.setZero();
  }
};

}  // namespace rocket::qp
