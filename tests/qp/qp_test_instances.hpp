#pragma once
// The QP solvers at the sizes several QP tests share, compiled once
// (tests/qp/instances/, library qp_test_instances) and linked by those tests.
//
// Tests call them through compiled_solve(solver, data, settings, solution). For
// the solvers below it is a function defined in the instance unit, so the
// calling unit never sees the solver's body. (An `extern template` declaration
// alone is not enough here: at -O1 GCC's front end still instantiates every
// member an extern template's caller reaches, for inlining; measured on one IPM
// solve call with the sanitizer flags, 14 s of a 22 s unit.) For any other
// solver, compiled_solve is its solve().
#include "firmware/qp/ipm.hpp"
#include "firmware/qp/qp_dims.hpp"
#include "host_sim/qp_condensing/full_condensing.hpp"
#include "host_sim/qp_condensing/partial_condensing.hpp"

namespace rocket::qp::test {

using SmallDims = OcpQpDims<4, 2, 20, 2, 2>;     // the condensing tests' problems
                                                 // (condensing_test_util.hpp)
using LandingDims = OcpQpDims<6, 2, 100, 2, 2>;  // the landing-sized problems

using IpmSmall = OcpQpIpm<double, SmallDims>;
using IpmSmallF32 = OcpQpIpm<float, SmallDims>;
using IpmLanding = OcpQpIpm<double, LandingDims>;
template <int NB>
using PartialSmall = PartialCondensingQpSolver<double, SmallDims, NB>;
using PartialSmallF32 = PartialCondensingQpSolver<float, SmallDims, 5>;
using FullSmall = FullCondensingQpSolver<double, SmallDims>;
using FullSmallF32 = FullCondensingQpSolver<float, SmallDims>;
using FullLanding = FullCondensingQpSolver<double, LandingDims>;

template <typename Solver>
[[nodiscard]] QpStatus compiled_solve(Solver& solver, const typename Solver::Data& d,
                                      const typename Solver::Settings& s, typename Solver::Solution& sol) {
  return solver.solve(d, s, sol);
}

// Defined in tests/qp/instances/ (one unit per solver).
[[nodiscard]] QpStatus compiled_solve(IpmSmall&, const IpmSmall::Data&, const IpmSmall::Settings&, IpmSmall::Solution&);
[[nodiscard]] QpStatus compiled_solve(IpmSmallF32&, const IpmSmallF32::Data&, const IpmSmallF32::Settings&,
                                      IpmSmallF32::Solution&);
[[nodiscard]] QpStatus compiled_solve(IpmLanding&, const IpmLanding::Data&, const IpmLanding::Settings&,
                                      IpmLanding::Solution&);
[[nodiscard]] QpStatus compiled_solve(PartialSmall<1>&, const PartialSmall<1>::Data&, const PartialSmall<1>::Settings&,
                                      PartialSmall<1>::Solution&);
[[nodiscard]] QpStatus compiled_solve(PartialSmall<2>&, const PartialSmall<2>::Data&, const PartialSmall<2>::Settings&,
                                      PartialSmall<2>::Solution&);
[[nodiscard]] QpStatus compiled_solve(PartialSmall<4>&, const PartialSmall<4>::Data&, const PartialSmall<4>::Settings&,
                                      PartialSmall<4>::Solution&);
[[nodiscard]] QpStatus compiled_solve(PartialSmall<5>&, const PartialSmall<5>::Data&, const PartialSmall<5>::Settings&,
                                      PartialSmall<5>::Solution&);
[[nodiscard]] QpStatus compiled_solve(PartialSmallF32&, const PartialSmallF32::Data&, const PartialSmallF32::Settings&,
                                      PartialSmallF32::Solution&);
[[nodiscard]] QpStatus compiled_solve(FullSmall&, const FullSmall::Data&, const FullSmall::Settings&,
                                      FullSmall::Solution&);
[[nodiscard]] QpStatus compiled_solve(FullSmallF32&, const FullSmallF32::Data&, const FullSmallF32::Settings&,
                                      FullSmallF32::Solution&);
[[nodiscard]] QpStatus compiled_solve(FullLanding&, const FullLanding::Data&, const FullLanding::Settings&,
                                      FullLanding::Solution&);

}  // namespace rocket::qp::test
