// The stage-wise IPM at the landing size (tests/qp/qp_test_instances.hpp).
#include "tests/qp/qp_test_instances.hpp"

namespace rocket::qp::test {
QpStatus compiled_solve(IpmLanding& solver, const IpmLanding::Data& d, const IpmLanding::Settings& s,
                        IpmLanding::Solution& sol) {
  return solver.solve(d, s, sol);
}
}  // namespace rocket::qp::test
