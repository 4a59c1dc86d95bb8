#pragma once
// sin and cos of the flight code. rocket::math::sin/cos are what every firmware formula calls (the
// generated dynamics, the vehicle parameters, the safe law).
//
// With ROCKET_PORTABLE_TRIG=1 (the flight images and their host twin, docs/targets.md) double arguments
// go to portable_sin/portable_cos below: only +, -, * and exact conversions, so the same source gives the
// same bits on every IEEE-754 machine that evaluates it as written (no contraction, no extended precision).
// Otherwise (host builds) they are the C library's, which differ between C libraries in the last bit.
// float arguments always take the C library's sinf/cosf (the single-precision image is not twinned).

#include <cmath>

#ifndef ROCKET_PORTABLE_TRIG
#define ROCKET_PORTABLE_TRIG 0
#endif

namespace rocket::math {

namespace detail {

// pi/2 = kPio2Hi + kPio2Mid + kPio2Lo: the first two carry 33 significant bits, so k * them is exact for
// |k| < 2^20 (Cody-Waite reduction).
constexpr double kPio2Hi = 0x1.921fb544p+0;
constexpr double kPio2Mid = 0x1.0b4611a6p-34;
constexpr double kPio2Lo = 0x1.3198a2e037073p-69;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
// Beyond this |x| the reduction loses accuracy; the result stays in [-1, 1].
constexpr double kReductionLimit = 1.0e5;

// Taylor coefficients, highest order first: sin(r) = r + r r2 P_sin(r2), cos(r) = 1 - r2/2 + r2^2 P_cos(r2)
// for |r| <= pi/4 (to r^17 and r^18; truncation < 1e-19 relative).
constexpr double kSinCoefficients[8] = {
    0x1.952c77030ad4ap-49,   // +1/17!
    -0x1.ae7f3e733b81fp-41,  // -1/15!
    0x1.6124613a86d09p-33,   // +1/13!
    -0x1.ae64567f544e4p-26,  // -1/11!
    0x1.71de3a556c734p-19,   // +1/9!
    -0x1.a01a01a01a01ap-13,  // -1/7!
    0x1.1111111111111p-7,    // +1/5!
    -0x1.5555555555555p-3,   // -1/3!
};
constexpr double kCosCoefficients[8] = {
    -0x1.6827863b97d97p-53,  // -1/18!
    0x1.ae7f3e733b81fp-45,   // +1/16!
    -0x1.93974a8c07c9dp-37,  // -1/14!
    0x1.1eed8eff8d898p-29,   // +1/12!
    -0x1.27e4fb7789f5cp-22,  // -1/10!
    0x1.a01a01a01a01ap-16,   // +1/8!
    -0x1.6c16c16c16c17p-10,  // -1/6!
    0x1.5555555555555p-5,    // +1/4!
};

inline double horner(const double (&c)[8], double r2) {
  double p = c[0];
  for (int i = 1; i < 8; ++i) p = p * r2 + c[i];
  return p;
}

inline double sin_kernel(double r) {
  if (std::fabs(r) < 0x1p-27) return r;  // r^3/6 is below half an ulp of r (and the sign of a zero is kept)
  const double r2 = r * r;
  return r + r * (r2 * horner(kSinCoefficients, r2));
}

inline double cos_kernel(double r) {
  const double r2 = r * r;
  const double p = horner(kCosCoefficients, r2);
  // 1 - r2/2 + r2^2 p, the large terms last so the rounding error stays below an ulp of the result
  const double half = 0.5 * r2;
  const double w = 1.0 - half;
  return w + (((1.0 - w) - half) + r2 * (r2 * p));
}

// x = k pi/2 + r, |r| <= ~pi/4; returns r and the quadrant k mod 4.
inline double reduce(double x, int& quadrant) {
  const double kf = x * kTwoOverPi;
  // round to nearest (ties away from zero) through an exact conversion; |kf| < 2^31 here
  const long k = static_cast<long>(kf < 0.0 ? kf - 0.5 : kf + 0.5);
  const double kd = static_cast<double>(k);
  quadrant = static_cast<int>(k & 3L);
  return ((x - kd * kPio2Hi) - kd * kPio2Mid) - kd * kPio2Lo;
}

// sin(x + q pi/2) from the reduced argument: quadrant q of sin, cos, -sin, -cos.
inline double quadrant_sin(double r, int q) {
  switch (q & 3) {
    case 0: return sin_kernel(r);
    case 1: return cos_kernel(r);
    case 2: return -sin_kernel(r);
    default: return -cos_kernel(r);
  }
}

// sin(x + offset pi/2) for the two functions below.
inline double shifted_sin(double x, int offset) {
  if (!(std::fabs(x) <= kReductionLimit)) {
    if (!std::isfinite(x)) return x - x;  // NaN
    x = std::fmod(x, 8.0 * kPio2Hi);  // exact; accuracy degrades beyond the limit
  }
  int q = 0;
  const double r = reduce(x, q);
  return quadrant_sin(r, q + offset);
}

}  // namespace detail

// sin(x) [rad]: within 2 ulp of the exact value for |x| <= 100 and 3 ulp for |x| <= 1e5
// (tests/model/test_trig.cpp); exactly odd; NaN for a non-finite x.
inline double portable_sin(double x) { return detail::shifted_sin(x, 0); }

// cos(x) [rad]: as portable_sin, exactly even.
inline double portable_cos(double x) { return detail::shifted_sin(x, 1); }

inline double sin(double x) {
#if ROCKET_PORTABLE_TRIG
  return portable_sin(x);
#else
  return std::sin(x);
#endif
}

inline double cos(double x) {
#if ROCKET_PORTABLE_TRIG
  return portable_cos(x);
#else
  return std::cos(x);
#endif
}

inline float sin(float x) { return std::sin(x); }
inline float cos(float x) { return std::cos(x); }

}  // namespace rocket::math
