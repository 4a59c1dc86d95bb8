#pragma once
// Landing-sized QPs for the condensing benchmark (qp_condensing_bench): nx = 6 (no previous-input states,
// unlike the flight layout mpc::LandingOcpDims, nx = 8), nu = 2, NBX = mpc::kLandingStateBounds = 2,
// NG = mpc::kLandingGeneralRows = 5, horizon N. The QP is the one the SQP builds (firmware/mpc:
// landing_config, the dynamics linearized along the iterate) after 3 SQP iterations from the cold-start
// rollout at the reference initial state; `next` is the receding-horizon successor (data shifted by one
// stage, x0 = x_1 of the solution plus a small disturbance), `shifted` the shifted solution of the first
// QP (its warm start).

#include <memory>

#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/sqp_settings.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "firmware/qp/ipm.hpp"

namespace rocket::qp::bench {

template <int N>
using BenchOcpDims = mpc::OcpDims<N, gen::LandingFormulationDims::substeps, mpc::kLandingStateBounds,
                                  mpc::kLandingGeneralRows>;
template <int N>
using BenchDims = typename BenchOcpDims<N>::Qp;

template <int N>
struct BenchProblem {
  using Dims = BenchDims<N>;
  OcpQpData<double, Dims> first, next;
  OcpQpSolution<double, Dims> solution, shifted;
  int first_iterations = 0;
};

template <typename D>
void shift_data(D& d) {
  const std::size_t Ns = d.A.size();
  for (std::size_t k = 0; k + 1 < Ns; ++k) {
    d.A[k] = d.A[k + 1];
    d.B[k] = d.B[k + 1];
    d.b[k] = d.b[k + 1];
    d.S[k] = d.S[k + 1];
    d.R[k] = d.R[k + 1];
    d.r[k] = d.r[k + 1];
    d.lbu[k] = d.lbu[k + 1];
    d.ubu[k] = d.ubu[k + 1];
    d.D[k] = d.D[k + 1];
  }
  for (std::size_t k = 0; k < Ns; ++k) {
    d.Q[k] = d.Q[k + 1];
    d.q[k] = d.q[k + 1];
    d.lbx[k] = d.lbx[k + 1];
    d.ubx[k] = d.ubx[k + 1];
    d.C[k] = d.C[k + 1];
    d.lg[k] = d.lg[k + 1];
    d.ug[k] = d.ug[k + 1];
    d.Zl_bx[k] = d.Zl_bx[k + 1];
    d.Zu_bx[k] = d.Zu_bx[k + 1];
    d.zl_bx[k] = d.zl_bx[k + 1];
    d.zu_bx[k] = d.zu_bx[k + 1];
    d.Zl_g[k] = d.Zl_g[k + 1];
    d.Zu_g[k] = d.Zu_g[k + 1];
    d.zl_g[k] = d.zl_g[k + 1];
    d.zu_g[k] = d.zu_g[k + 1];
  }
}

// Built once per N (heap: host-side benchmark code).
template <int N>
const BenchProblem<N>& bench_problem() {
  static const std::unique_ptr<BenchProblem<N>> p = [] {
    using Sqp = mpc::SqpSolver<double, BenchOcpDims<N>>;
    auto sqp = std::make_unique<Sqp>();
    auto out = std::make_unique<BenchProblem<N>>();
    typename Sqp::State x0;
    x0 << 100.0, 600.0, 1.04, 0.0, 0.0, 0.0;  // reference mission start [m, m, rad, m/s, m/s, rad/s]
    sqp->configure(mpc::landing_config<double>(), mpc::SqpSettings<double>{});
    sqp->cold_start(x0);
    (void)sqp->solve(x0, 3);  // the QP data are then those of the 4th linearization
    out->first = sqp->qp_data();
    auto ipm = std::make_unique<OcpQpIpm<double, BenchDims<N>>>();
    (void)ipm->solve(out->first, default_settings<double>(), out->solution);
    out->first_iterations = out->solution.iterations;
    out->next = out->first;
    shift_data(out->next);
    out->next.x0 = out->solution.x[1];
    out->next.x0(0) += 0.5;  // [m] disturbance
    out->next.x0(4) -= 0.2;  // [m/s]
    out->shifted = out->solution;
    out->shifted.shift();
    return out;
  }();
  return *p;
}

}  // namespace rocket::qp::bench
