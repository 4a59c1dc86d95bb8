// Partial condensing, blocks of 5 stages, double
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(PartialSmall<5>& solver, const PartialSmall<5>::Data& d, const PartialSmall<5>::Settings& s,
                        PartialSmall<5>::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
