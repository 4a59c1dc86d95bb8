// Partial condensing, blocks of 4 stages, double
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(PartialSmall<4>& solver, const PartialSmall<4>::Data& d, const PartialSmall<4>::Settings& s,
                        PartialSmall<4>::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
