// The condensing tests' problems and their conversions at SmallDims, compiled once.
#include "tests/qp/condensing_test_util.hpp"

namespace rocket::qp::test {
template OcpQpData<float, SmallDims> to_float<SmallDims>(const OcpQpData<double, SmallDims>&);
template KktErrors kkt_errors<SmallDims>(const OcpQpData<double, SmallDims>&,
                                         const OcpQpSolution<double, SmallDims>&);
}  // namespace rocket::qp::test

namespace rocket::qp::condensing_test {

// Active input bounds, soft state bounds (one row soft, necessarily violated near x0; one hard),
// one soft and one hard general row, an L1-only stage.
Data mixed_problem(unsigned seed) {
  auto d = test::random_ocp<Dims>(seed);
  test::random_general_rows(d, seed + 1u);
  d.idxbx = {0, 3};
  d.soft_bx = {true, false};
  d.soft_g = {true, false};
  d.x0 << 2.0, -1.0, 0.5, 1.5;
  for (auto& l : d.lbu) l.setConstant(-0.5);
  for (auto& u : d.ubu) u.setConstant(0.5);
  for (std::size_t k = 0; k <= static_cast<std::size_t>(kN); ++k) {
    d.lbx[k] << -0.05, -3.0;
    d.ubx[k] << 0.05, 3.0;
    d.lg[k] << -0.2, -kInf;
    d.ug[k] << 0.2, 4.0;
  }
  test::set_soft_weights(d, 10.0, 1.0);
  d.Zl_bx[3].setZero();  // L1-only penalty on one stage
  d.Zu_bx[3].setZero();
  return d;
}

// Everything soft, tight boxes: many active and violated rows.
Data soft_problem(unsigned seed) {
  auto d = test::random_ocp<Dims>(seed);
  test::random_general_rows(d, seed + 1u);
  d.idxbx = {1, 2};
  d.soft_bx = {true, true};
  d.soft_g = {true, true};
  d.x0 << 1.0, 0.8, -0.6, 0.5;
  for (auto& l : d.lbu) l.setConstant(-0.4);
  for (auto& u : d.ubu) u.setConstant(0.4);
  for (std::size_t k = 0; k <= static_cast<std::size_t>(kN); ++k) {
    d.lbx[k] << -0.3, -0.1;
    d.ubx[k] << 0.3, 0.1;
    d.lg[k] << -0.3, -0.8;
    d.ug[k] << 0.3, 0.8;
  }
  test::set_soft_weights(d, 5.0, 0.5);
  return d;
}

}  // namespace rocket::qp::condensing_test
