// Shared helpers of the model tests: random evaluation points and 5-point central differences.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "firmware/model/model_types.hpp"

namespace rocket::model::test {

struct EvalPoint {
  State<double> s;        // [m, m, rad, m/s, m/s, rad/s]
  Input<double> u;        // [N, rad]
  ModelParams<double> p;  // [kg, m, m/s^2, m/s^2, m/s^2, rad/s^2]
};

// A point anywhere in (and somewhat beyond) the flight envelope, with non-reference vehicles.
inline EvalPoint random_point(std::mt19937_64& rng) {
  auto uni = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  EvalPoint pt;
  pt.s << uni(-1000.0, 1000.0), uni(-50.0, 1500.0), uni(-1.5, 1.5), uni(-60.0, 60.0), uni(-60.0, 60.0),
      uni(-2.0, 2.0);
  pt.u << uni(0.0, 600.0), uni(-0.4, 0.4);
  pt.p << uni(5.0, 60.0), uni(2.0, 20.0), uni(1.0, 12.0), uni(-2.0, 2.0), uni(-2.0, 2.0), uni(-0.5, 0.5);
  return pt;
}

inline Eigen::Matrix<double, kNz, 1> stack(const State<double>& s, const Input<double>& u) {
  Eigen::Matrix<double, kNz, 1> z;
  z << s, u;
  return z;
}

// FD step for variable z_j: relative to its magnitude (thrust is O(100) N, angles O(1) rad).
inline double fd_step(double zj) { return 1e-3 * std::max(1.0, std::abs(zj)); }

// d g / d z by the 5-point central stencil (error O(delta^4)); g: R^cols -> R^rows.
template <int Rows, int Cols, typename G>
Eigen::Matrix<double, Rows, Cols> central_difference(const G& g, const Eigen::Matrix<double, Cols, 1>& z) {
  Eigen::Matrix<double, Rows, Cols> J;
  for (int j = 0; j < Cols; ++j) {
    const double d = fd_step(z[j]);
    auto at = [&](double offset) {
      Eigen::Matrix<double, Cols, 1> zz = z;
      zz[j] += offset;
      return Eigen::Matrix<double, Rows, 1>(g(zz));
    };
    J.col(j) = (-at(2.0 * d) + 8.0 * at(d) - 8.0 * at(-d) + at(-2.0 * d)) / (12.0 * d);
  }
  return J;
}

// Largest entry-wise error |a - e| / max(1, |e|).
template <typename A, typename E>
double max_rel_error(const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<E>& expected) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < expected.cols(); ++j) {
    for (Eigen::Index i = 0; i < expected.rows(); ++i) {
      const double a = static_cast<double>(actual(i, j));
      const double e = static_cast<double>(expected(i, j));
      worst = std::max(worst, std::abs(a - e) / std::max(1.0, std::abs(e)));
    }
  }
  return worst;
}

}  // namespace rocket::model::test
