#pragma once
// Outcome of one SQP call (an RTI feedback or a full solve).

#include <cstdint>

namespace rocket::mpc {

enum class SqpStatus : std::uint8_t {
  Solved,            // full mode: NLP KKT residual below tolerance; RTI: the QP was solved
  MaxIterations,     // full mode: SQP iteration cap reached (last iterate returned)
  BudgetExhausted,   // full mode: the deadline passed between iterations (last iterate returned)
  QpMaxIterations,   // the QP hit its iteration cap; its last iterate was used
  QpFailed,          // the QP failed (min step, infeasible, non-finite); the iterate was not updated
  LineSearchFailed,  // full mode: no sufficient decrease along the QP direction
  NonFinite,         // NaN/Inf in the linearization or the step; the iterate was not updated
  InvalidInput,      // x0 or configuration not finite / out of range
  NotPrepared,       // feedback() without a successful prepare()
};

constexpr const char* to_string(SqpStatus s) {
  switch (s) {
    case SqpStatus::Solved: return "solved";
    case SqpStatus::MaxIterations: return "max_iterations";
    case SqpStatus::BudgetExhausted: return "budget_exhausted";
    case SqpStatus::QpMaxIterations: return "qp_max_iterations";
    case SqpStatus::QpFailed: return "qp_failed";
    case SqpStatus::LineSearchFailed: return "line_search_failed";
    case SqpStatus::NonFinite: return "non_finite";
    case SqpStatus::InvalidInput: return "invalid_input";
    case SqpStatus::NotPrepared: return "not_prepared";
  }
  return "unknown";
}

// True when the returned trajectory is usable as a plan.
constexpr bool usable(SqpStatus s) {
  return s == SqpStatus::Solved || s == SqpStatus::MaxIterations || s == SqpStatus::BudgetExhausted || s == SqpStatus::QpMaxIterations ||
         s == SqpStatus::LineSearchFailed;
}

}  // namespace rocket::mpc
