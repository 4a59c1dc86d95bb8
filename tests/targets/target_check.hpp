#pragma once
// A minimal self-checking harness for target-side test programs (no GoogleTest on bare metal):
// checks print a line on failure, main() returns the failure count (semihosting exit code on mps2).

#include <cmath>
#include <cstdio>

namespace rocket::targets::test {

struct Harness {
  int checks = 0;
  int failures = 0;

  void check(bool ok, const char* what, const char* file, int line) {
    ++checks;
    if (!ok) {
      ++failures;
      std::printf("FAIL %s:%d: %s\n", file, line, what);
    }
  }
  // |a - b| <= tol (NaN fails).
  void near(double a, double b, double tol, const char* what, const char* file, int line) {
    ++checks;
    if (!(std::fabs(a - b) <= tol)) {
      ++failures;
      std::printf("FAIL %s:%d: %s: %.17g vs %.17g (tol %.3g)\n", file, line, what, a, b, tol);
    }
  }
  int finish(const char* name) const {
    std::printf("%s: %d checks, %d failures\n", name, checks, failures);
    std::printf("%d passed, %d failed\n", checks - failures, failures);
    return failures == 0 ? 0 : 1;
  }
};

}  // namespace rocket::targets::test

#define TARGET_CHECK(h, cond) (h).check((cond), #cond, __FILE__, __LINE__)
#define TARGET_NEAR(h, a, b, tol) (h).near(static_cast<double>(a), static_cast<double>(b), static_cast<double>(tol), #a " ~ " #b, __FILE__, __LINE__)
