// Continuous dynamics sdot = f(s, u; p) and its derivatives: Eigen wrappers over the code
// generated from codegen/rocket_model.py (firmware/generated/rocket_dynamics.hpp).
#pragma once

#include "firmware/generated/rocket_dynamics.hpp"
#include "firmware/model/model_types.hpp"

namespace rocket::model {

// sdot [m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2] at state s, input u, parameters p.
template <typename T>
State<T> continuous_dynamics(const State<T>& s, const Input<T>& u, const ModelParams<T>& p) {
  State<T> f;
  gen::dynamics(s.data(), u.data(), p.data(), f.data());
  return f;
}

// f = sdot, A = df/ds (nx x nx), B = df/du (nx x nu).
template <typename T>
void continuous_jacobians(const State<T>& s, const Input<T>& u, const ModelParams<T>& p, State<T>& f,
                          StateJacobian<T>& A, InputJacobian<T>& B) {
  gen::dynamics_jacobian(s.data(), u.data(), p.data(), f.data(), A.data(), B.data());
}

// P = df/dp (nx x np): derivative with respect to the model parameters (mass, length, gravity, d).
template <typename T>
ParameterJacobian<T> continuous_parameter_jacobian(const State<T>& s, const Input<T>& u, const ModelParams<T>& p) {
  ParameterJacobian<T> P;
  gen::dynamics_parameter_jacobian(s.data(), u.data(), p.data(), P.data());
  return P;
}

// H = d^2(lambda^T f)/dz^2 (nz x nz, symmetric), z = [s; u]; lambda (nx) weights f.
template <typename T>
void continuous_lagrangian_hessian(const State<T>& s, const Input<T>& u, const ModelParams<T>& p,
                                   const State<T>& lambda, StateInputHessian<T>& H) {
  gen::dynamics_hessian(s.data(), u.data(), p.data(), lambda.data(), H.data());
}

// Convenience overload returning the Hessian.
template <typename T>
StateInputHessian<T> continuous_lagrangian_hessian(const State<T>& s, const Input<T>& u,
                                                   const ModelParams<T>& p, const State<T>& lambda) {
  StateInputHessian<T> H;
  continuous_lagrangian_hessian(s, u, p, lambda, H);
  return H;
}

}  // namespace rocket::model
