// The firmware's portable sin/cos (firmware/common/trig.hpp): accuracy against the long-double C library,
// exact symmetry, the quadrant boundaries, and the non-finite and huge arguments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "firmware/common/trig.hpp"

namespace rocket::math::test {
namespace {

// |a - exact| in units in the last place of the double nearest the exact value.
double ulps(double a, long double exact) {
  const double r = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(r), std::numeric_limits<double>::infinity()) - std::fabs(r);
  return static_cast<double>(std::fabs(static_cast<long double>(a) - exact)) / ulp;
}

struct Worst {
  double sin = 0.0, cos = 0.0;
};

Worst worst_over(double limit, int samples, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> dist(-limit, limit);
  Worst w;
  for (int i = 0; i < samples; ++i) {
    const double x = dist(rng);
    const long double xl = x;
    w.sin = std::max(w.sin, ulps(portable_sin(x), std::sin(xl)));
    w.cos = std::max(w.cos, ulps(portable_cos(x), std::cos(xl)));
  }
  return w;
}

TEST(PortableTrig, WithinTwoUlpOnTheFlightRange) {
  if (std::numeric_limits<long double>::digits <= 53) GTEST_SKIP() << "long double is no wider than double here";
  for (const double limit : {0.8, 4.0, 100.0}) {
    const Worst w = worst_over(limit, 200000, 7);
    EXPECT_LE(w.sin, 2.0) << "|x| <= " << limit;
    EXPECT_LE(w.cos, 2.0) << "|x| <= " << limit;
  }
}

TEST(PortableTrig, WithinThreeUlpToTheReductionLimit) {
  if (std::numeric_limits<long double>::digits <= 53) GTEST_SKIP() << "long double is no wider than double here";
  const Worst w = worst_over(1e5, 200000, 11);
  EXPECT_LE(w.sin, 3.0);
  EXPECT_LE(w.cos, 3.0);
}

TEST(PortableTrig, QuadrantBoundariesAndZeros) {
  if (std::numeric_limits<long double>::digits <= 53) GTEST_SKIP() << "long double is no wider than double here";
  const long double pio4 = std::atan(1.0L);
  for (int k = -40; k <= 40; ++k) {
    const double c = static_cast<double>(k * pio4);
    for (double x = std::nextafter(c, -1e9), i = 0; i < 5; ++i, x = std::nextafter(x, 1e9)) {
      const long double xl = x;
      EXPECT_LE(ulps(portable_sin(x), std::sin(xl)), 2.0) << "x = " << x;
      EXPECT_LE(ulps(portable_cos(x), std::cos(xl)), 2.0) << "x = " << x;
    }
  }
  EXPECT_EQ(portable_sin(0.0), 0.0);
  EXPECT_TRUE(std::signbit(portable_sin(-0.0)));
  EXPECT_EQ(portable_cos(0.0), 1.0);
  EXPECT_EQ(portable_sin(1e-300), 1e-300);
}

TEST(PortableTrig, ExactlyOddAndEven) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> dist(0.0, 1e4);
  for (int i = 0; i < 100000; ++i) {
    const double x = dist(rng);
    ASSERT_EQ(portable_sin(-x), -portable_sin(x)) << x;
    ASSERT_EQ(portable_cos(-x), portable_cos(x)) << x;
  }
}

TEST(PortableTrig, NonFiniteGivesNaNAndHugeStaysBounded) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(portable_sin(inf)));
  EXPECT_TRUE(std::isnan(portable_cos(-inf)));
  EXPECT_TRUE(std::isnan(portable_sin(std::numeric_limits<double>::quiet_NaN())));
  for (const double x : {1e6, -3.7e9, 1e15, 1.7e308, -1.7e308}) {
    const double s = portable_sin(x), c = portable_cos(x);
    EXPECT_TRUE(std::isfinite(s) && std::fabs(s) <= 1.0) << x;
    EXPECT_TRUE(std::isfinite(c) && std::fabs(c) <= 1.0) << x;
    EXPECT_NEAR(s * s + c * c, 1.0, 1e-15) << x;
  }
}

}  // namespace
}  // namespace rocket::math::test
