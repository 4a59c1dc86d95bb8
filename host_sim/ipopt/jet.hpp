// Forward-mode automatic differentiation scalar for host-side derivatives of the firmware's templates
// (the RK4 step with respect to its interval length: rk4_interval_derivatives.hpp). Host only.
//
// Jet<V, K> carries a value and its derivatives along K seeded directions. V is double, or a Jet itself for
// second derivatives: Jet<Jet<double, K>, 1> seeded with direction e_j in the inner and e_h in the outer Jet
// carries d/dh of the K first derivatives, i.e. one row of a Hessian. Only the operations the generated
// dynamics and the RK4 templates use are defined (+, -, *, /, sin, cos); sin and cos are found by argument-
// dependent lookup beside the firmware's `using ::rocket::math::sin`.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include "firmware/common/trig.hpp"

namespace rocket::ipopt {

template <typename V, int K>
struct Jet {
  static constexpr std::size_t kDirections = static_cast<std::size_t>(K);
  V a{};                           // value
  std::array<V, kDirections> d{};  // derivative along direction i, i = 0..K-1

  Jet() = default;
  // A constant (all derivatives zero); implicit, as the templates write T(6) and mix literals.
  Jet(double value) : a(value) {}  // NOLINT(google-explicit-constructor)
  Jet(const V& value, int direction) : a(value) { d[static_cast<std::size_t>(direction)] = V(1.0); }
  template <typename W = V, typename = std::enable_if_t<!std::is_same_v<W, double>>>
  explicit Jet(const V& value) : a(value) {}

  friend Jet operator+(const Jet& x, const Jet& y) {
    Jet r;
    r.a = x.a + y.a;
    for (std::size_t i = 0; i < kDirections; ++i) r.d[i] = x.d[i] + y.d[i];
    return r;
  }
  friend Jet operator-(const Jet& x, const Jet& y) {
    Jet r;
    r.a = x.a - y.a;
    for (std::size_t i = 0; i < kDirections; ++i) r.d[i] = x.d[i] - y.d[i];
    return r;
  }
  friend Jet operator-(const Jet& x) {
    Jet r;
    r.a = -x.a;
    for (std::size_t i = 0; i < kDirections; ++i) r.d[i] = -x.d[i];
    return r;
  }
  friend Jet operator+(const Jet& x) { return x; }
  friend Jet operator*(const Jet& x, const Jet& y) {
    Jet r;
    r.a = x.a * y.a;
    for (std::size_t i = 0; i < kDirections; ++i) r.d[i] = x.d[i] * y.a + x.a * y.d[i];
    return r;
  }
  friend Jet operator/(const Jet& x, const Jet& y) {
    Jet r;
    r.a = x.a / y.a;
    for (std::size_t i = 0; i < kDirections; ++i) r.d[i] = (x.d[i] - r.a * y.d[i]) / y.a;
    return r;
  }
  Jet& operator+=(const Jet& y) { return *this = *this + y; }
  Jet& operator-=(const Jet& y) { return *this = *this - y; }
  Jet& operator*=(const Jet& y) { return *this = *this * y; }
  Jet& operator/=(const Jet& y) { return *this = *this / y; }

  friend Jet sin(const Jet& x) {
    using ::rocket::math::cos;
    using ::rocket::math::sin;
    const V c = cos(x.a);
    Jet r;
    r.a = sin(x.a);
    for (std::size_t i = 0; i < kDirections; ++i) r.d[i] = c * x.d[i];
    return r;
  }
  friend Jet cos(const Jet& x) {
    using ::rocket::math::cos;
    using ::rocket::math::sin;
    const V s = sin(x.a);
    Jet r;
    r.a = cos(x.a);
    for (std::size_t i = 0; i < kDirections; ++i) r.d[i] = -(s * x.d[i]);
    return r;
  }
};

}  // namespace rocket::ipopt

namespace Eigen {

// Lets Eigen's fixed-size matrices (model::State<T>, ...) hold Jets.
template <typename V, int K>
struct NumTraits<rocket::ipopt::Jet<V, K>> : GenericNumTraits<rocket::ipopt::Jet<V, K>> {
  using Real = rocket::ipopt::Jet<V, K>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = K + 1,
    MulCost = 3 * K + 1
  };
};

}  // namespace Eigen
