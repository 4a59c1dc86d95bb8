// Fixed-size Eigen types of the rocket model (heap-free, any scalar T = float or double).
// State order [x, y, alpha, vx, vy, alpha_rate], input order [thrust, nozzle]; see
// docs/conventions.md. Sizes come from the generated firmware/generated/rocket_dims.hpp.
#pragma once

#include <Eigen/Core>

#include "firmware/generated/rocket_dims.hpp"

namespace rocket::model {

inline constexpr int kNx = gen::ModelDims::nx;  // 6 states
inline constexpr int kNu = gen::ModelDims::nu;  // 2 inputs
inline constexpr int kNp = gen::ModelDims::np;  // 6 runtime model parameters
inline constexpr int kNz = gen::ModelDims::nz;  // 8 = nx + nu, z = [s; u]
inline constexpr int kNd = 3;                   // disturbance accelerations d = [d_x, d_y, d_alpha]
static_assert(kNx == 6 && kNu == 2 && kNp == 6 && kNz == kNx + kNu,
              "model_types.hpp assumes the generated 6-state, 2-input model");
static_assert(gen::kDisturbanceX + 1 == gen::kDisturbanceY && gen::kDisturbanceY + 1 == gen::kDisturbanceAlpha &&
                  gen::kDisturbanceAlpha + 1 == kNp,
              "the disturbance accelerations are the last kNd model parameters");

// [m, m, rad, m/s, m/s, rad/s] world frame: x right, y up, alpha clockwise from vertical.
template <typename T>
using State = Eigen::Matrix<T, kNx, 1>;

// [N, rad] thrust, nozzle angle (clockwise relative to the body).
template <typename T>
using Input = Eigen::Matrix<T, kNu, 1>;

// [kg, m, m/s^2, m/s^2, m/s^2, rad/s^2] model parameters p = [mass, length, gravity, d] (gen::ParamIndex order).
template <typename T>
using ModelParams = Eigen::Matrix<T, kNp, 1>;

// [m/s^2, m/s^2, rad/s^2] world frame: unmodelled accelerations added to x'', y'', alpha'' (0: the nominal model).
template <typename T>
using Disturbance = Eigen::Matrix<T, kNd, 1>;

// nx x nx, d(sdot or s_next)/ds.
template <typename T>
using StateJacobian = Eigen::Matrix<T, kNx, kNx>;

// nx x nu, d(sdot or s_next)/du.
template <typename T>
using InputJacobian = Eigen::Matrix<T, kNx, kNu>;

// nx x np, d(sdot)/dp.
template <typename T>
using ParameterJacobian = Eigen::Matrix<T, kNx, kNp>;

// nx x nz, [A B]: derivative with respect to z = [s; u].
template <typename T>
using StateInputJacobian = Eigen::Matrix<T, kNx, kNz>;

// nz x nz, symmetric second derivative with respect to z = [s; u].
template <typename T>
using StateInputHessian = Eigen::Matrix<T, kNz, kNz>;

}  // namespace rocket::model
