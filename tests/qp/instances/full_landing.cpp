// Full condensing + dense IPM at the landing size
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(FullLanding& solver, const FullLanding::Data& d, const FullLanding::Settings& s,
                        FullLanding::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
