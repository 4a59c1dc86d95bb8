#pragma once
// Compile-time sizes of a stage-wise optimal-control QP (see docs/qp-solver.md).

namespace rocket::qp {

// NX states, NU inputs, horizon N (stages 0..N, inputs 0..N-1), NBX bounded state components per
// stage (stages 1..N), NG general constraint rows per stage (stages 0..N).
template <int NX, int NU, int N, int NBX, int NG>
struct OcpQpDims {
  static_assert(NX > 0, "need at least one state");
  static_assert(NU > 0, "need at least one input");
  static_assert(N > 0, "need a horizon of at least one interval");
  static_assert(NBX >= 0 && NBX <= NX, "0 <= NBX <= NX");
  static_assert(NG >= 0, "NG >= 0");

  static constexpr int nx = NX;
  static constexpr int nu = NU;
  static constexpr int horizon = N;
  static constexpr int nbx = NBX;
  static constexpr int ng = NG;

  static constexpr int nz = NU + NX;         // stage variable z_k = [u_k; x_k]
  static constexpr int ni = NU + NBX + NG;   // inequality rows per stage: [u; x[idxbx]; C x + D u]
};

}  // namespace rocket::qp
