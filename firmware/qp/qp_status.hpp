#pragma once
// Outcome of one QP solve.

#include <cstdint>

namespace rocket::qp {

enum class QpStatus : std::uint8_t {
  Solved,         // all four scaled residuals below their tolerances
  MaxIterations,  // iteration cap reached; the solution holds the last (finite) iterate
  MinStep,        // the step length fell below settings.min_step; last finite iterate returned
  NonFinite,      // a NaN/Inf appeared in the iteration; last finite iterate returned
  Infeasible,     // the hard constraints admit no point (dual iterates diverge, primal residual stalls)
  InvalidInput,   // NaN/Inf in the data, lb > ub on a hard row, bad idxbx, negative soft weights
  BudgetExhausted,  // the caller's deadline passed between iterations; the solution holds the last iterate
};

constexpr const char* to_string(QpStatus s) {
  switch (s) {
    case QpStatus::Solved: return "solved";
    case QpStatus::MaxIterations: return "max_iterations";
    case QpStatus::MinStep: return "min_step";
    case QpStatus::NonFinite: return "non_finite";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::InvalidInput: return "invalid_input";
    case QpStatus::BudgetExhausted: return "budget_exhausted";
  }
  return "unknown";
}

}  // namespace rocket::qp
