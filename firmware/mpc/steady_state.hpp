#pragma once
// Steady-state target of offset-free MPC: the hover (zero velocities, zero accelerations) that holds the
// vehicle still against the estimated disturbance d, solved on the generated model by Newton's method.
//   0 = f(s, u; p(m, d)) at s = [x, y, alpha, 0, 0, 0], unknowns (alpha, F, theta).
// Pure math, fixed work (kIterations), heap-free.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

#include "firmware/generated/rocket_dims.hpp"
#include "firmware/model/continuous_model.hpp"
#include "firmware/model/vehicle_params.hpp"

namespace rocket::mpc {

template <typename T>
struct SteadyState {
  T alpha = T(0);   // [rad] attitude that points the thrust against gravity and d
  T thrust = T(0);  // [N]
  T nozzle = T(0);  // [rad]
  bool valid = false;  // converged inside the actuator box; else the nominal hover (d = 0) is returned
};

// Hover of vehicle v (its mass) against the disturbance accelerations d [m/s^2, m/s^2, rad/s^2].
template <typename T>
SteadyState<T> steady_hover(const model::VehicleParams<T>& v, const model::Disturbance<T>& d) {
  constexpr int kIterations = 6;  // quadratic convergence from the nominal hover; |d| << g
  const model::ModelParams<T> p = model::model_parameters(v, d);
  Eigen::Matrix<T, 3, 1> w(T(0), v.mass * v.gravity, T(0));  // (alpha, F, theta)
  for (int it = 0; it < kIterations; ++it) {
    model::State<T> s = model::State<T>::Zero();
    s[gen::kAlpha] = w[0];
    model::Input<T> u(w[1], w[2]);
    model::State<T> f;
    model::StateJacobian<T> A;
    model::InputJacobian<T> B;
    model::continuous_jacobians(s, u, p, f, A, B);
    Eigen::Matrix<T, 3, 3> J;
    J.col(0) = A.col(gen::kAlpha).template tail<3>();
    J.template rightCols<2>() = B.template bottomRows<3>();
    const Eigen::Matrix<T, 3, 1> step = J.inverse() * f.template tail<3>();
    w -= step;
  }
  model::State<T> s = model::State<T>::Zero();
  s[gen::kAlpha] = w[0];
  const model::State<T> f = model::continuous_dynamics(s, model::Input<T>(w[1], w[2]), p);
  const T residual = f.template tail<3>().cwiseAbs().maxCoeff();  // [m/s^2, m/s^2, rad/s^2]
  SteadyState<T> out;
  out.valid = w.allFinite() && residual <= T(1e-3) && w[1] >= v.thrust_min && w[1] <= v.thrust_max && std::fabs(w[2]) <= v.nozzle_max &&
              std::fabs(w[0]) < T(0.5);
  if (out.valid) {
    out.alpha = w[0];
    out.thrust = w[1];
    out.nozzle = w[2];
  } else {
    out.thrust = v.mass * v.gravity;
  }
  return out;
}

}  // namespace rocket::mpc
