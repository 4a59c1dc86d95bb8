#pragma once
// The work one control tick may do, shared by every solve of that tick (feedback, fallbacks, retries,
// preparation, re-initialization): IPM iterations summed over all its QPs, SQP iterations (full mode and
// re-initialization), and an optional wall-clock deadline checked between IPM iterations.
// Each solve takes its iterations from the budget; a solve that finds it empty does not start.

#include "firmware/common/clock.hpp"

namespace rocket::mpc {

struct WorkBudget {
  static constexpr int kUnlimited = 1 << 30;
  int qp_iterations = kUnlimited;   // IPM iterations left this tick
  int sqp_iterations = kUnlimited;  // SQP iterations (linearizations with a QP) left this tick
  Deadline deadline{};              // inactive: no wall-clock limit

  // The iteration cap of the next QP: its own cap, or what is left.
  int qp_cap(int cap) const { return cap < qp_iterations ? cap : qp_iterations; }
  bool exhausted() const { return qp_iterations <= 0 || sqp_iterations <= 0 || deadline.expired(); }
};

}  // namespace rocket::mpc
