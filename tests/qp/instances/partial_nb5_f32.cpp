// Partial condensing, blocks of 5 stages, float
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(PartialSmallF32& solver, const PartialSmallF32::Data& d, const PartialSmallF32::Settings& s,
                        PartialSmallF32::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
