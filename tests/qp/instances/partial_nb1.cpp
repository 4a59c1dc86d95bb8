// Partial condensing, blocks of 1 stages, double
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(PartialSmall<1>& solver, const PartialSmall<1>::Data& d, const PartialSmall<1>::Settings& s,
                        PartialSmall<1>::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
