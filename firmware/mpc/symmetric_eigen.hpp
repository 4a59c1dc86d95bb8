#pragma once
// Eigen-decomposition of a small fixed-size symmetric matrix by cyclic Jacobi rotations.
// Bounded work (at most max_sweeps sweeps of n(n-1)/2 rotations), no allocation, no library code that
// keeps a heap fallback: used for the stage-wise projection of the exact Hessian onto the PD cone.

#include <cmath>

#include <Eigen/Core>

namespace rocket::mpc {

// A = V diag(lambda) V' for symmetric A (only the values of A are used, both triangles).
// Returns the number of sweeps done; stops when every off-diagonal entry is below
// eps * ||A||_F, or after max_sweeps.
template <typename T, int Nm>
int symmetric_eigen(const Eigen::Matrix<T, Nm, Nm>& A, Eigen::Matrix<T, Nm, 1>& lambda,
                    Eigen::Matrix<T, Nm, Nm>& V, int max_sweeps = 16) {
  Eigen::Matrix<T, Nm, Nm> M = T(0.5) * (A + A.transpose());
  V.setIdentity();
  const T tol = Eigen::NumTraits<T>::epsilon() * M.norm();  // 0 for M = 0: no sweep
  int sweep = 0;
  for (; sweep < max_sweeps; ++sweep) {
    T off = T(0);
    for (int p = 0; p < Nm; ++p)
      for (int q = p + 1; q < Nm; ++q) off = std::fmax(off, std::fabs(M(p, q)));
    if (off <= tol) break;
    for (int p = 0; p < Nm; ++p) {
      for (int q = p + 1; q < Nm; ++q) {
        const T apq = M(p, q);
        if (std::fabs(apq) <= tol) continue;
        // rotation angle that zeroes M(p, q): tan(2 phi) = 2 apq / (aqq - app)
        const T theta = (M(q, q) - M(p, p)) / (T(2) * apq);
        const T t = std::copysign(T(1), theta) / (std::fabs(theta) + std::sqrt(theta * theta + T(1)));
        const T c = T(1) / std::sqrt(t * t + T(1));
        const T s = t * c;
        for (int k = 0; k < Nm; ++k) {  // M <- M J (columns p, q)
          const T mkp = M(k, p), mkq = M(k, q);
          M(k, p) = c * mkp - s * mkq;
          M(k, q) = s * mkp + c * mkq;
        }
        for (int k = 0; k < Nm; ++k) {  // M <- J' M (rows p, q)
          const T mpk = M(p, k), mqk = M(q, k);
          M(p, k) = c * mpk - s * mqk;
          M(q, k) = s * mpk + c * mqk;
        }
        for (int k = 0; k < Nm; ++k) {  // V <- V J
          const T vkp = V(k, p), vkq = V(k, q);
          V(k, p) = c * vkp - s * vkq;
          V(k, q) = s * vkp + c * vkq;
        }
      }
    }
  }
  lambda = M.diagonal();
  return sweep;
}

}  // namespace rocket::mpc
