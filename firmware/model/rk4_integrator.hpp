// Discrete model: classic RK4 over one interval h with M equal substeps, the input held constant
// (zero-order hold), plus exact first- and second-order derivatives of the step.
//
//   s_next = F(s, u) = Phi_M(s, u),   one substep of length hs = h / M:
//     k1 = f(x), k2 = f(x + hs/2 k1), k3 = f(x + hs/2 k2), k4 = f(x + hs k3)
//     x+ = x + hs/6 (k1 + 2 k2 + 2 k3 + k4)
//
// The derivatives are those of this arithmetic (not of the exact flow): forward sensitivities
// through every stage and substep for [A B] = dF/d[s; u], and a forward-over-adjoint sweep for the
// Hessian of mu^T F. Heap-free; T = float or double.
#pragma once

#include <cstddef>

#include "firmware/generated/rocket_dynamics.hpp"
#include "firmware/model/model_types.hpp"

namespace rocket::model {

// s_next [state units] after h [s], with M RK4 substeps (compile-time) and u held constant.
template <int M, typename T>
State<T> rk4_step(const State<T>& s, const Input<T>& u, const ModelParams<T>& p, T h) {
  static_assert(M >= 1, "at least one RK4 substep");
  const T hs = h / T(M);
  const T half = T(0.5) * hs;
  const T third = hs / T(3);
  const T sixth = hs / T(6);
  T w[gen::kDynamicsHeldTerms];  // (u, p)-only terms, constant over the interval
  gen::dynamics_held_terms(u.data(), p.data(), w);
  State<T> x = s;
  State<T> k;
  State<T> stage;
  State<T> acc;
  for (int m = 0; m < M; ++m) {
    gen::dynamics_held(x.data(), u.data(), p.data(), w, k.data());
    acc.noalias() = x + sixth * k;
    stage.noalias() = x + half * k;
    gen::dynamics_held(stage.data(), u.data(), p.data(), w, k.data());
    acc.noalias() += third * k;
    stage.noalias() = x + half * k;
    gen::dynamics_held(stage.data(), u.data(), p.data(), w, k.data());
    acc.noalias() += third * k;
    stage.noalias() = x + hs * k;
    gen::dynamics_held(stage.data(), u.data(), p.data(), w, k.data());
    x.noalias() = acc + sixth * k;
  }
  return x;
}

// s_next and AB = [A B] = d s_next / d[s; u] (nx x nz), exact forward sensitivities of the RK4
// arithmetic. This is the control-tick path: one generated call per stage, no temporaries
// beyond a few fixed-size locals.
template <int M, typename T>
void rk4_step_with_sensitivities(const State<T>& s, const Input<T>& u, const ModelParams<T>& p, T h,
                                 State<T>& s_next, StateInputJacobian<T>& AB) {
  static_assert(M >= 1, "at least one RK4 substep");
  const T hs = h / T(M);
  const T half = T(0.5) * hs;
  const T third = hs / T(3);
  const T sixth = hs / T(6);

  T w[gen::kForwardSensitivityHeldTerms];  // (u, p)-only terms, constant over the interval
  gen::dynamics_forward_sensitivity_held_terms(u.data(), p.data(), w);

  State<T> x = s;                 // substep start state
  StateInputJacobian<T>& S = AB;  // dx/dz at the substep start, z = [s; u]
  State<T> k;                     // stage derivative f(stage)
  StateInputJacobian<T> K;        // d k / dz
  State<T> stage;                 // stage state
  StateInputJacobian<T> Ss;       // d stage / dz
  State<T> acc;                   // x + sum_i b_i hs k_i so far
  StateInputJacobian<T> Sacc;     // its derivative

  for (int m = 0; m < M; ++m) {
    // Stage 1. At the first substep dx/dz = [I 0], so dk1/dz = [A B] directly.
    if (m == 0) {
      gen::dynamics_jacobian(x.data(), u.data(), p.data(), k.data(), K.data(), K.data() + kNx * kNx);
      Sacc.noalias() = sixth * K;
      Sacc.template leftCols<kNx>().diagonal().array() += T(1);
      Ss.noalias() = half * K;
      Ss.template leftCols<kNx>().diagonal().array() += T(1);
    } else {
      gen::dynamics_forward_sensitivity_held(x.data(), u.data(), p.data(), w, S.data(), k.data(), K.data());
      Sacc.noalias() = S + sixth * K;
      Ss.noalias() = S + half * K;
    }
    acc.noalias() = x + sixth * k;
    stage.noalias() = x + half * k;

    // Stage 2.
    gen::dynamics_forward_sensitivity_held(stage.data(), u.data(), p.data(), w, Ss.data(), k.data(),
                                           K.data());
    acc.noalias() += third * k;
    Sacc.noalias() += third * K;
    stage.noalias() = x + half * k;
    if (m == 0) {
      Ss.noalias() = half * K;
      Ss.template leftCols<kNx>().diagonal().array() += T(1);
    } else {
      Ss.noalias() = S + half * K;
    }

    // Stage 3.
    gen::dynamics_forward_sensitivity_held(stage.data(), u.data(), p.data(), w, Ss.data(), k.data(),
                                           K.data());
    acc.noalias() += third * k;
    Sacc.noalias() += third * K;
    stage.noalias() = x + hs * k;
    if (m == 0) {
      Ss.noalias() = hs * K;
      Ss.template leftCols<kNx>().diagonal().array() += T(1);
    } else {
      Ss.noalias() = S + hs * K;
    }

    // Stage 4 and the substep update.
    gen::dynamics_forward_sensitivity_held(stage.data(), u.data(), p.data(), w, Ss.data(), k.data(),
                                           K.data());
    x.noalias() = acc + sixth * k;
    S.noalias() = Sacc + sixth * K;
  }
  s_next = x;
}

// s_next, A = d s_next / ds (nx x nx) and B = d s_next / du (nx x nu).
template <int M, typename T>
void rk4_step_with_sensitivities(const State<T>& s, const Input<T>& u, const ModelParams<T>& p, T h,
                                 State<T>& s_next, StateJacobian<T>& A, InputJacobian<T>& B) {
  StateInputJacobian<T> AB;
  rk4_step_with_sensitivities<M>(s, u, p, h, s_next, AB);
  A = AB.template leftCols<kNx>();
  B = AB.template rightCols<kNu>();
}

// H = d^2 (mu^T s_next) / dz^2 (nz x nz, exact and symmetric), z = [s; u], for the multipliers
// mu (nx) of the dynamics constraint. Forward pass: stage points, their sensitivities W_i and
// Jacobians; reverse pass: the adjoint weights lambda_i of every stage derivative k_i; then
//   H = sum_i [W_i; 0 I]^T (d^2 (lambda_i^T f) / dz^2)(stage_i) [W_i; 0 I].
// Host-side (Ipopt reference): keeps 4 M stages on the stack, ~ 4 M (nx + nx nz + nx nx) scalars.
template <int M, typename T>
void rk4_step_lagrangian_hessian(const State<T>& s, const Input<T>& u, const ModelParams<T>& p, T h,
                                 const State<T>& mu, StateInputHessian<T>& H) {
  static_assert(M >= 1, "at least one RK4 substep");
  constexpr std::size_t kStages = 4u * static_cast<std::size_t>(M);
  const T hs = h / T(M);
  const T half = T(0.5) * hs;
  const T third = hs / T(3);
  const T sixth = hs / T(6);
  // Stage i of a substep starts at x + c_i hs k_{i-1}; the step is x + hs sum_i b_i k_i.
  const T c[4] = {T(0), half, half, hs};
  const T b[4] = {sixth, third, third, sixth};

  State<T> stage_state[kStages];              // stage points
  StateInputJacobian<T> stage_sens[kStages];  // d stage / dz
  StateJacobian<T> stage_A[kStages];          // df/ds at the stage point

  State<T> x = s;
  StateInputJacobian<T> S = StateInputJacobian<T>::Zero();
  S.template leftCols<kNx>().setIdentity();
  State<T> k = State<T>::Zero();
  StateInputJacobian<T> K = StateInputJacobian<T>::Zero();
  InputJacobian<T> Bi;
  for (int m = 0; m < M; ++m) {
    State<T> acc = x;
    StateInputJacobian<T> Sacc = S;
    for (int i = 0; i < 4; ++i) {
      const int n = 4 * m + i;
      stage_state[n].noalias() = x + c[i] * k;
      stage_sens[n].noalias() = S + c[i] * K;
      gen::dynamics_jacobian(stage_state[n].data(), u.data(), p.data(), k.data(), stage_A[n].data(),
                             Bi.data());
      K.noalias() = stage_A[n] * stage_sens[n];
      K.template rightCols<kNu>() += Bi;
      acc.noalias() += b[i] * k;
      Sacc.noalias() += b[i] * K;
    }
    x = acc;
    S = Sacc;
  }

  // Reverse sweep: x_bar = d(mu^T s_next)/dx at each substep start, lambda = d/dk_i.
  H.setZero();
  State<T> x_bar = mu;
  State<T> lambda[4];
  State<T> stage_bar;
  StateInputHessian<T> W = StateInputHessian<T>::Zero();  // d[stage; u]/dz
  W.template bottomRightCorner<kNu, kNu>().setIdentity();
  StateInputHessian<T> Hf;
  StateInputHessian<T> HfW;
  for (int m = M - 1; m >= 0; --m) {
    State<T> x_bar_prev = x_bar;
    stage_bar.setZero();
    for (int i = 3; i >= 0; --i) {
      const int n = 4 * m + i;
      // k_i feeds the step (weight b_i) and the next stage point (weight c_{i+1}).
      lambda[i] = b[i] * x_bar;
      if (i < 3) {
        lambda[i].noalias() += c[i + 1] * stage_bar;
      }
      stage_bar.noalias() = stage_A[n].transpose() * lambda[i];
      x_bar_prev += stage_bar;
    }
    for (int i = 0; i < 4; ++i) {
      const int n = 4 * m + i;
      gen::dynamics_hessian(stage_state[n].data(), u.data(), p.data(), lambda[i].data(), Hf.data());
      W.template topRows<kNx>() = stage_sens[n];
      HfW.noalias() = Hf * W;
      H.noalias() += W.transpose() * HfW;
    }
    x_bar = x_bar_prev;
  }
  // Exact symmetry (the sum above is symmetric up to rounding).
  H = T(0.5) * (H + H.transpose()).eval();
}

// Convenience overload returning the Hessian.
template <int M, typename T>
StateInputHessian<T> rk4_step_lagrangian_hessian(const State<T>& s, const Input<T>& u,
                                                 const ModelParams<T>& p, T h, const State<T>& mu) {
  StateInputHessian<T> H;
  rk4_step_lagrangian_hessian<M>(s, u, p, h, mu, H);
  return H;
}

}  // namespace rocket::model
