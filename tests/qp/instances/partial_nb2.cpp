// Partial condensing, blocks of 2 stages, double
// (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(PartialSmall<2>& solver, const PartialSmall<2>::Data& d, const PartialSmall<2>::Settings& s,
                        PartialSmall<2>::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
