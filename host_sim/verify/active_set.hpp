// The active inequality sides of two primal points of the landing OCP, compared: the "same active set" part
// of `rocketsim verify`'s same-minimum criterion (docs/verification.md).
#pragma once

#include "firmware/qp/qp_data.hpp"
#include "host_sim/ipopt/ipopt_solver.hpp"

namespace rocket::verify {

using QpData = qp::OcpQpData<double, ipopt::Dims::Qp>;

struct ActiveSetComparison {
  int active_a = 0;  // sides active at point a
  int active_b = 0;  // sides active at point b
  int only_a = 0;    // active at a and not near the bound at b
  int only_b = 0;    // active at b and not near the bound at a
  bool same() const { return only_a == 0 && only_b == 0; }
};

// Every finite side of the OCP's inequalities (the QP data's input bounds, stages 0..N-1; state bounds and
// general rows, stages 1..N; soft or hard) at two points. With gap = value - bound on a lower side and
// bound - value on an upper one (negative when violated), in the side's own units, a side is active at a
// point when gap <= active * max(1, |bound|), and near the bound when gap <= near * max(1, |bound|)
// (near >= active). The active sets are the same when every side active at one point is near the bound at
// the other: a side is not counted as changed because one solution holds it less tightly than the other.
ActiveSetComparison compare_active_sets(const QpData& d, const ipopt::StateTrajectory& xa,
                                        const ipopt::InputTrajectory& ua, const ipopt::StateTrajectory& xb,
                                        const ipopt::InputTrajectory& ub, double active, double near);

}  // namespace rocket::verify
