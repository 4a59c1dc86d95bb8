#pragma once
// The OCP's state: the vehicle's state s (model::State, nx_s = 6) followed by the inputs of the previous
// interval whose rate the formulation penalises (Dims::nr of them: the last nr inputs, so nr = 1 is the
// nozzle, nr = 2 thrust and nozzle):
//   x = [s; v],  v = u_prev[nu - nr .. nu)          (Dims::nx = nx_s + nr)
//   x_{k+1} = [F(s_k, u_k); E u_k]                  (F: RK4 of the generated model; E selects the rate inputs)
// so the stage cost can hold |(u_k - v_k) / h|^2 (input rates) and x_0 = [s_0; the command in flight].
// With nr = 0 the OCP state is the vehicle's state.

#include <Eigen/Core>

#include "firmware/model/model_types.hpp"
#include "firmware/model/rk4_integrator.hpp"

namespace rocket::mpc {

template <typename T, typename Dims>
struct OcpModel {
  static constexpr int NS = model::kNx;        // vehicle states
  static constexpr int NU = Dims::nu;          // inputs
  static constexpr int NR = Dims::nr;          // previous-input states
  static constexpr int NX = Dims::nx;          // OCP states, NS + NR
  static constexpr int kFirstRateInput = NU - NR;
  static_assert(NX == NS + NR && NR >= 0 && NR <= NU, "OCP state = vehicle state + previous inputs");

  using State = Eigen::Matrix<T, NX, 1>;
  using Input = model::Input<T>;
  using StateJacobian = Eigen::Matrix<T, NX, NX>;
  using InputJacobian = Eigen::Matrix<T, NX, NU>;
  using StateInputHessian = Eigen::Matrix<T, NX + NU, NX + NU>;  // [x; u] order

  // The OCP state of vehicle state s with the input u_prev in flight.
  static State augment(const model::State<T>& s, const Input& u_prev) {
    State x;
    x.template head<NS>() = s;
    if constexpr (NR > 0) x.template tail<NR>() = u_prev.template tail<NR>();
    return x;
  }

  static model::State<T> vehicle(const State& x) { return x.template head<NS>(); }

  // x_{k+1} after interval h [s].
  template <int M>
  static State step(const State& x, const Input& u, const model::ModelParams<T>& p, T h) {
    State next;
    next.template head<NS>() = model::rk4_step<M>(model::State<T>(x.template head<NS>()), u, p, h);
    if constexpr (NR > 0) next.template tail<NR>() = u.template tail<NR>();
    return next;
  }

  // x_{k+1}, A = dx_{k+1}/dx (NX x NX) and B = dx_{k+1}/du (NX x NU).
  template <int M>
  static void step_with_sensitivities(const State& x, const Input& u, const model::ModelParams<T>& p, T h,
                                      State& next, StateJacobian& A, InputJacobian& B) {
    if constexpr (NR == 0) {
      model::rk4_step_with_sensitivities<M>(x, u, p, h, next, A, B);
    } else {
      model::State<T> s_next;
      model::StateJacobian<T> As;
      model::InputJacobian<T> Bs;
      model::rk4_step_with_sensitivities<M>(model::State<T>(x.template head<NS>()), u, p, h, s_next, As, Bs);
      next.template head<NS>() = s_next;
      next.template tail<NR>() = u.template tail<NR>();
      A.setZero();
      A.template topLeftCorner<NS, NS>() = As;
      B.setZero();
      B.template topRows<NS>() = Bs;
      for (int j = 0; j < NR; ++j) B(NS + j, kFirstRateInput + j) = T(1);
    }
  }

  // H = d^2 (mu' x_{k+1}) / d[x; u]^2 ((NX + NU) square): the vehicle's RK4 part only (the previous-input
  // states are linear in u).
  template <int M>
  static void lagrangian_hessian(const State& x, const Input& u, const model::ModelParams<T>& p, T h,
                                 const State& mu, StateInputHessian& H) {
    model::StateInputHessian<T> Hs;
    model::rk4_step_lagrangian_hessian<M>(model::State<T>(x.template head<NS>()), u, p, h,
                                          model::State<T>(mu.template head<NS>()), Hs);
    if constexpr (NR == 0) {
      H = Hs;
    } else {
      H.setZero();
      H.template topLeftCorner<NS, NS>() = Hs.template topLeftCorner<NS, NS>();
      H.template block<NS, NU>(0, NX) = Hs.template topRightCorner<NS, NU>();
      H.template block<NU, NS>(NX, 0) = Hs.template bottomLeftCorner<NU, NS>();
      H.template bottomRightCorner<NU, NU>() = Hs.template bottomRightCorner<NU, NU>();
    }
  }
};

}  // namespace rocket::mpc
