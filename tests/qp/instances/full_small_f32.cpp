// Full condensing + dense IPM at the condensing tests' size, float
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(FullSmallF32& solver, const FullSmallF32::Data& d, const FullSmallF32::Settings& s,
                        FullSmallF32::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
