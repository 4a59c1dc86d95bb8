// Full condensing + dense IPM at the condensing tests' size, double
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(FullSmall& solver, const FullSmall::Data& d, const FullSmall::Settings& s,
                        FullSmall::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
