#include "host_sim/verify/active_set.hpp"

#include <cmath>
#include <cstddef>

namespace rocket::verify {

namespace {

bool present(double bound) { return std::isfinite(bound) && std::fabs(bound) < 1e20; }

struct Tolerances {
  double active;
  double near;
};

// Counts one side: value_a, value_b against bound (lower: value >= bound).
void side(double value_a, double value_b, double bound, bool lower, Tolerances t, ActiveSetComparison& c) {
  if (!present(bound)) return;
  const double scale = std::fmax(1.0, std::fabs(bound));
  const double gap_a = lower ? value_a - bound : bound - value_a;
  const double gap_b = lower ? value_b - bound : bound - value_b;
  const bool active_a = gap_a <= t.active * scale;
  const bool active_b = gap_b <= t.active * scale;
  c.active_a += active_a ? 1 : 0;
  c.active_b += active_b ? 1 : 0;
  c.only_a += (active_a && !(gap_b <= t.near * scale)) ? 1 : 0;
  c.only_b += (active_b && !(gap_a <= t.near * scale)) ? 1 : 0;
}

}  // namespace

ActiveSetComparison compare_active_sets(const QpData& d, const ipopt::StateTrajectory& xa,
                                        const ipopt::InputTrajectory& ua, const ipopt::StateTrajectory& xb,
                                        const ipopt::InputTrajectory& ub, double active, double near) {
  constexpr int N = ipopt::kHorizon;
  const Tolerances tolerance{active, near};
  ActiveSetComparison c;
  for (int k = 0; k <= N; ++k) {
    const auto sk = static_cast<std::size_t>(k);
    if (k < N) {
      for (int i = 0; i < ipopt::Dims::nu; ++i) {
        side(ua[sk][i], ub[sk][i], d.lbu[sk][i], true, tolerance, c);
        side(ua[sk][i], ub[sk][i], d.ubu[sk][i], false, tolerance, c);
      }
    }
    if (k == 0) continue;  // no constraint acts on x_0
    for (int i = 0; i < ipopt::Dims::nbx; ++i) {
      const int j = d.idxbx[static_cast<std::size_t>(i)];
      side(xa[sk][j], xb[sk][j], d.lbx[sk][i], true, tolerance, c);
      side(xa[sk][j], xb[sk][j], d.ubx[sk][i], false, tolerance, c);
    }
    if constexpr (ipopt::Dims::ng > 0) {
      Eigen::Matrix<double, ipopt::Dims::ng, 1> ra = d.C[sk] * xa[sk];
      Eigen::Matrix<double, ipopt::Dims::ng, 1> rb = d.C[sk] * xb[sk];
      if (k < N) {
        ra += d.D[sk] * ua[sk];
        rb += d.D[sk] * ub[sk];
      }
      for (int i = 0; i < ipopt::Dims::ng; ++i) {
        side(ra[i], rb[i], d.lg[sk][i], true, tolerance, c);
        side(ra[i], rb[i], d.ug[sk][i], false, tolerance, c);
      }
    }
  }
  return c;
}

}  // namespace rocket::verify
