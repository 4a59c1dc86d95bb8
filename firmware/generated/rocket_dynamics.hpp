// rocket_dynamics.hpp: continuous dynamics and derivatives from codegen/rocket_model.py
// Generated from codegen/missions/reference.toml by codegen/generate.py. DO NOT EDIT.
// To change it, edit the mission file or codegen/*.py and run
// `cmake --build <build> --target regenerate` (docs/adding-a-vehicle.md).
// inputs-sha256: e918b211f3ca1c5254eaece28bae22c08cd2b6089fe16fe8c088d6e4ca264e7b
// (SHA-256 over the mission file bytes and the generator sources codegen/*.py)
#pragma once

// Raw-array templates over the scalar type T (float, double); all matrices column-major.
// s = [x, y, alpha, vx, vy, alpha_rate] [m, m, rad, m/s, m/s, rad/s], world x right, y up,
// alpha positive clockwise from vertical; u = [thrust F [N], nozzle theta [rad], positive
// clockwise]; p = [mass [kg], length [m], gravity [m/s^2], disturbance d = [d_x, d_y,
// d_alpha] [m/s^2, m/s^2, rad/s^2]].
//   x''     =  F/m sin(alpha + theta) + d_x
//   y''     =  F/m cos(alpha + theta) - g + d_y
//   alpha'' = -(r/I) F sin(theta) + d_alpha,  r = L/2, I = m L^2 / 12

#include <cmath>

#include "firmware/common/trig.hpp"

namespace rocket::gen {

// r(p) [m]: distance of the nozzle below the centre of mass, r = L/2.
template <typename T>
inline T nozzle_arm(const T* p) {
  return T(0.5) * p[1];
}

// I(p) [kg m^2]: moment of inertia about the centre of mass, I = m L^2 / 12.
template <typename T>
inline T moment_of_inertia(const T* p) {
  return (T(1) / T(12)) * (p[1] * p[1]) * p[0];
}

// Continuous dynamics f = sdot(s, u; p).
// s[6] state, u[2] input, p[6] parameters -> f[6] [m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2].
template <typename T>
inline void dynamics(const T* s, const T* u, const T* p, T* f) {
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  const T c0 = s[2] + u[1];
  const T c1 = u[0] / p[0];
  f[0] = s[3];
  f[1] = s[4];
  f[2] = s[5];
  f[3] = c1 * sin(c0) + p[3];
  f[4] = c1 * cos(c0) + p[4] - p[2];
  f[5] = p[5] - T(6) * c1 * sin(u[1]) / p[1];
}

// f (as in dynamics) and its Jacobians A = df/ds (6 x 6) and B = df/du (6 x 2),
// column-major: A[j * 6 + i] = df_i / ds_j, B[j * 6 + i] = df_i / du_j.
template <typename T>
inline void dynamics_jacobian(const T* s, const T* u, const T* p, T* f, T* A, T* B) {
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  const T c0 = s[2] + u[1];
  const T c1 = u[0] / p[0];
  const T c2 = sin(c0);
  const T c3 = sin(u[1]);
  const T c4 = cos(c0);
  const T c5 = c1 * c4;
  const T c6 = -c1 * c2;
  const T c7 = (T(1) / p[0]);
  const T c8 = T(6) / p[1];
  for (int i = 0; i < 36; ++i) {
    A[i] = T(0);
  }
  B[0] = T(0);
  B[1] = T(0);
  B[2] = T(0);
  B[6] = T(0);
  B[7] = T(0);
  B[8] = T(0);
  f[0] = s[3];
  f[1] = s[4];
  f[2] = s[5];
  f[3] = c1 * c2 + p[3];
  f[4] = c1 * c4 + p[4] - p[2];
  f[5] = p[5] - T(6) * c1 * c3 / p[1];
  A[15] = c5;
  A[16] = c6;
  A[18] = T(1);
  A[25] = T(1);
  A[32] = T(1);
  B[3] = c2 * c7;
  B[4] = c4 * c7;
  B[5] = -c3 * c7 * c8;
  B[9] = c5;
  B[10] = c6;
  B[11] = -c1 * c8 * cos(u[1]);
}

// P = df/dp (6 x 6, column-major: P[j * 6 + i] = df_i / dp_j), the derivative the
// navigation filter needs for the mass and the disturbance accelerations.
template <typename T>
inline void dynamics_parameter_jacobian(const T* s, const T* u, const T* p, T* P) {
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  const T c0 = s[2] + u[1];
  const T c1 = u[0] / (p[0] * p[0]);
  const T c2 = T(6) * sin(u[1]);
  for (int i = 0; i < 36; ++i) {
    P[i] = T(0);
  }
  P[3] = -c1 * sin(c0);
  P[4] = -c1 * cos(c0);
  P[5] = c1 * c2 / p[1];
  P[11] = u[0] * c2 / ((p[1] * p[1]) * p[0]);
  P[16] = T(-1);
  P[21] = T(1);
  P[28] = T(1);
  P[35] = T(1);
}

// H = d^2(lambda^T f) / dz^2 (8 x 8, symmetric, column-major), z = [s; u].
// lambda[6] weights of the components of f.
template <typename T>
inline void dynamics_hessian(const T* s, const T* u, const T* p, const T* lambda, T* H) {
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  const T c0 = s[2] + u[1];
  const T c1 = sin(c0);
  const T c2 = (T(1) / p[0]);
  const T c3 = c2 * lambda[3];
  const T c4 = cos(c0);
  const T c5 = c2 * lambda[4];
  const T c6 = u[0] * c1 * c3 + u[0] * c4 * c5;
  const T c7 = -c6;
  const T c8 = c1 * c5;
  const T c9 = c3 * c4 - c8;
  const T c10 = (T(1) / p[1]);
  const T c11 = -T(6) * c10 * c2 * lambda[5] * cos(u[1]) + c2 * c4 * lambda[3] - c8;
  for (int i = 0; i < 64; ++i) {
    H[i] = T(0);
  }
  H[18] = c7;
  H[22] = c9;
  H[23] = c7;
  H[50] = c9;
  H[55] = c11;
  H[58] = c7;
  H[62] = c11;
  H[63] = T(6) * u[0] * c10 * c2 * lambda[5] * sin(u[1]) - c6;
}

// Forward sensitivity product for integrators with the input held over the interval:
// given S = ds/dz (6 x 8, column-major; z = [s0; u], the integrator's variables) at
// the evaluation point s, writes f (as in dynamics) and dS = A S + B [0 I] (6 x 8,
// column-major), i.e. d f(s(z), u) / dz. Structural zeros of A and B are skipped.
// dS must not alias S.
template <typename T>
inline void dynamics_forward_sensitivity(
    const T* s,
    const T* u,
    const T* p,
    const T* S,
    T* f,
    T* dS) {
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  const T c0 = s[2] + u[1];
  const T c1 = u[0] / p[0];
  const T c2 = sin(c0);
  const T c3 = sin(u[1]);
  const T c4 = cos(c0);
  const T c5 = c1 * c4;
  const T c6 = c1 * c2;
  const T c7 = (T(1) / p[0]);
  const T c8 = T(6) / p[1];
  dS[5] = T(0);
  dS[11] = T(0);
  dS[17] = T(0);
  dS[23] = T(0);
  dS[29] = T(0);
  dS[35] = T(0);
  f[0] = s[3];
  f[1] = s[4];
  f[2] = s[5];
  f[3] = c1 * c2 + p[3];
  f[4] = c1 * c4 + p[4] - p[2];
  f[5] = p[5] - T(6) * c1 * c3 / p[1];
  dS[0] = S[3];
  dS[1] = S[4];
  dS[2] = S[5];
  dS[3] = S[2] * c5;
  dS[4] = -S[2] * c6;
  dS[6] = S[9];
  dS[7] = S[10];
  dS[8] = S[11];
  dS[9] = S[8] * c5;
  dS[10] = -S[8] * c6;
  dS[12] = S[15];
  dS[13] = S[16];
  dS[14] = S[17];
  dS[15] = S[14] * c5;
  dS[16] = -S[14] * c6;
  dS[18] = S[21];
  dS[19] = S[22];
  dS[20] = S[23];
  dS[21] = S[20] * c5;
  dS[22] = -S[20] * c6;
  dS[24] = S[27];
  dS[25] = S[28];
  dS[26] = S[29];
  dS[27] = S[26] * c5;
  dS[28] = -S[26] * c6;
  dS[30] = S[33];
  dS[31] = S[34];
  dS[32] = S[35];
  dS[33] = S[32] * c5;
  dS[34] = -S[32] * c6;
  dS[36] = S[39];
  dS[37] = S[40];
  dS[38] = S[41];
  dS[39] = S[38] * c5 + c2 * c7;
  dS[40] = -S[38] * c6 + c4 * c7;
  dS[41] = -c3 * c7 * c8;
  dS[42] = S[45];
  dS[43] = S[46];
  dS[44] = S[47];
  dS[45] = S[44] * c5 + c5;
  dS[46] = -S[44] * c6 - c6;
  dS[47] = -c1 * c8 * cos(u[1]);
}

// Held-input variants for integrators: the input u is constant over an interval, so
// everything that depends only on (u, p) is computed once by *_held_terms.

// Number of held-input terms of dynamics_held.
inline constexpr int kDynamicsHeldTerms = 2;

// Held-input terms of dynamics (they depend only on u and p):
// writes w[kDynamicsHeldTerms], once per interval of constant input.
template <typename T>
inline void dynamics_held_terms(const T* u, const T* p, T* w) {
  using ::rocket::math::sin;
  w[0] = u[0] / p[0];
  w[1] = sin(u[1]);
}

// dynamics, given w from
// dynamics_held_terms(u, p, w) for this u and p.
template <typename T>
inline void dynamics_held(const T* s, const T* u, const T* p, const T* w, T* f) {
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  const T c0 = s[2] + u[1];
  const T c2 = sin(c0);
  const T c4 = cos(c0);
  f[0] = s[3];
  f[1] = s[4];
  f[2] = s[5];
  f[3] = w[0] * c2 + p[3];
  f[4] = w[0] * c4 + p[4] - p[2];
  f[5] = p[5] - T(6) * w[0] * w[1] / p[1];
}

// Number of held-input terms of dynamics_forward_sensitivity_held.
inline constexpr int kForwardSensitivityHeldTerms = 5;

// Held-input terms of dynamics_forward_sensitivity (they depend only on u and p):
// writes w[kForwardSensitivityHeldTerms], once per interval of constant input.
template <typename T>
inline void dynamics_forward_sensitivity_held_terms(const T* u, const T* p, T* w) {
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  w[0] = u[0] / p[0];
  w[1] = sin(u[1]);
  w[2] = (T(1) / p[0]);
  w[3] = T(6) / p[1];
  w[4] = cos(u[1]);
}

// dynamics_forward_sensitivity, given w from
// dynamics_forward_sensitivity_held_terms(u, p, w) for this u and p.
template <typename T>
inline void dynamics_forward_sensitivity_held(
    const T* s,
    const T* u,
    const T* p,
    const T* w,
    const T* S,
    T* f,
    T* dS) {
  using ::rocket::math::cos;
  using ::rocket::math::sin;
  const T c0 = s[2] + u[1];
  const T c2 = sin(c0);
  const T c4 = cos(c0);
  const T c5 = w[0] * c4;
  const T c6 = w[0] * c2;
  dS[5] = T(0);
  dS[11] = T(0);
  dS[17] = T(0);
  dS[23] = T(0);
  dS[29] = T(0);
  dS[35] = T(0);
  f[0] = s[3];
  f[1] = s[4];
  f[2] = s[5];
  f[3] = w[0] * c2 + p[3];
  f[4] = w[0] * c4 + p[4] - p[2];
  f[5] = p[5] - T(6) * w[0] * w[1] / p[1];
  dS[0] = S[3];
  dS[1] = S[4];
  dS[2] = S[5];
  dS[3] = S[2] * c5;
  dS[4] = -S[2] * c6;
  dS[6] = S[9];
  dS[7] = S[10];
  dS[8] = S[11];
  dS[9] = S[8] * c5;
  dS[10] = -S[8] * c6;
  dS[12] = S[15];
  dS[13] = S[16];
  dS[14] = S[17];
  dS[15] = S[14] * c5;
  dS[16] = -S[14] * c6;
  dS[18] = S[21];
  dS[19] = S[22];
  dS[20] = S[23];
  dS[21] = S[20] * c5;
  dS[22] = -S[20] * c6;
  dS[24] = S[27];
  dS[25] = S[28];
  dS[26] = S[29];
  dS[27] = S[26] * c5;
  dS[28] = -S[26] * c6;
  dS[30] = S[33];
  dS[31] = S[34];
  dS[32] = S[35];
  dS[33] = S[32] * c5;
  dS[34] = -S[32] * c6;
  dS[36] = S[39];
  dS[37] = S[40];
  dS[38] = S[41];
  dS[39] = S[38] * c5 + c2 * w[2];
  dS[40] = -S[38] * c6 + c4 * w[2];
  dS[41] = -w[1] * w[2] * w[3];
  dS[42] = S[45];
  dS[43] = S[46];
  dS[44] = S[47];
  dS[45] = S[44] * c5 + c5;
  dS[46] = -S[44] * c6 - c6;
  dS[47] = -w[0] * w[3] * w[4];
}

}  // namespace rocket::gen
