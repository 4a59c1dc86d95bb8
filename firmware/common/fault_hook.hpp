#pragma once
// Test-only fault injection into the solver (docs/faults.md). Compiled in where ROCKET_FAULT_INJECTION is 1
// (the host build: its tests and rocketsim); the flight images leave it 0, and FaultHook is then an empty type
// whose query is the constant QpFault::None, so no trace of it reaches flight code.

#include <cstdint>

#ifndef ROCKET_FAULT_INJECTION
#define ROCKET_FAULT_INJECTION 0
#endif

namespace rocket {

// What happens to one QP solve (a cold retry inside the same tick is a solve of its own).
enum class QpFault : std::uint8_t {
  None,
  IterationCap,   // the QP's tolerances are zero: it runs to its iteration cap (the most work a solve can do)
  Failure,        // the QP does its work, and its result is then declared failed (QpStatus::MinStep)
  NonFiniteData,  // a NaN enters the QP's data (a dynamics offset) before the solve
};

constexpr const char* to_string(QpFault f) {
  switch (f) {
    case QpFault::None: return "none";
    case QpFault::IterationCap: return "qp_iteration_cap";
    case QpFault::Failure: return "qp_failure";
    case QpFault::NonFiniteData: return "qp_nonfinite";
  }
  return "unknown";
}

#if ROCKET_FAULT_INJECTION
// A function pointer plus its context (no virtual calls, no heap), asked once per QP solve.
struct FaultHook {
  QpFault (*next_qp)(void* context) = nullptr;
  void* context = nullptr;
  QpFault qp() const { return next_qp != nullptr ? next_qp(context) : QpFault::None; }
};
#else
struct FaultHook {
  static constexpr QpFault qp() { return QpFault::None; }
};
#endif

}  // namespace rocket
