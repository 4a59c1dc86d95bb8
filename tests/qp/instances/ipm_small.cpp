// The stage-wise IPM at the condensing tests' size, double and float
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(IpmSmall& solver, const IpmSmall::Data& d, const IpmSmall::Settings& s,
                        IpmSmall::Solution& sol) {
  return solver.solve(d, s, sol);
}
QpStatus compiled_solve(IpmSmallF32& solver, const IpmSmallF32::Data& d, const IpmSmallF32::Settings& s,
                        IpmSmallF32::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
