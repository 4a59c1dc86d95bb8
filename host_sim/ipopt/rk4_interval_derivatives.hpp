// Derivatives of the firmware's discrete model s+ = F(s, u, h) (firmware/model/rk4_integrator.hpp) with
// respect to the interval length h, for problems with a free final time (fuel_optimal_tnlp.hpp). They are
// the template model::rk4_step itself evaluated on Jets (jet.hpp): the derivatives of the same RK4
// arithmetic, as rk4_step_with_sensitivities and rk4_step_lagrangian_hessian give the s and u parts.
// Host only.
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "firmware/model/model_types.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "host_sim/ipopt/jet.hpp"

namespace rocket::ipopt {

inline constexpr int kStepArgs = model::kNz + 1;           // w = [s; u; h]: 6 + 2 + 1
using StepArgVector = Eigen::Matrix<double, kStepArgs, 1>;  // over w
using StepJacobian = Eigen::Matrix<double, model::kNx, kStepArgs>;  // nx x 9, dF/dw

// F(s, u, h) and dF/dh [state units / s], M RK4 substeps.
template <int M>
void rk4_step_interval_derivative(const model::State<double>& s, const model::Input<double>& u,
                                  const model::ModelParams<double>& p, double h, model::State<double>& next,
                                  model::State<double>& dnext_dh) {
  using J = Jet<double, 1>;
  model::State<J> sj;
  model::Input<J> uj;
  model::ModelParams<J> pj;
  for (int i = 0; i < model::kNx; ++i) sj[i] = J(s[i]);
  for (int i = 0; i < model::kNu; ++i) uj[i] = J(u[i]);
  for (int i = 0; i < model::kNp; ++i) pj[i] = J(p[i]);
  const model::State<J> out = model::rk4_step<M, J>(sj, uj, pj, J(h, 0));
  for (int i = 0; i < model::kNx; ++i) {
    next[i] = out[i].a;
    dnext_dh[i] = out[i].d[0];
  }
}

// Second-order terms of the step for the multipliers mu (nx) of its defect:
//   jacobian     dF/dw (nx x 9), w = [s; u; h]
//   hessian_row  d/dh grad_w (mu' F) (9): the h row and column of the Hessian of mu' F over w
// (the [s; u] block is rk4_step_lagrangian_hessian's).
struct StepIntervalTerms {
  model::State<double> next;
  StepJacobian jacobian;
  StepArgVector hessian_row;
};

template <int M>
StepIntervalTerms rk4_step_interval_terms(const model::State<double>& s, const model::Input<double>& u,
                                          const model::ModelParams<double>& p, double h,
                                          const model::State<double>& mu) {
  using Inner = Jet<double, kStepArgs>;  // d/dw
  using J = Jet<Inner, 1>;               // d/dh of the value and of d/dw
  model::State<J> sj;
  model::Input<J> uj;
  model::ModelParams<J> pj;
  for (int i = 0; i < model::kNx; ++i) sj[i] = J(Inner(s[i], i));
  for (int i = 0; i < model::kNu; ++i) uj[i] = J(Inner(u[i], model::kNx + i));
  for (int i = 0; i < model::kNp; ++i) pj[i] = J(p[i]);
  const J hj(Inner(h, model::kNz), 0);
  const model::State<J> out = model::rk4_step<M, J>(sj, uj, pj, hj);
  StepIntervalTerms t;
  t.hessian_row.setZero();
  for (int i = 0; i < model::kNx; ++i) {
    t.next[i] = out[i].a.a;
    for (int j = 0; j < kStepArgs; ++j) {
      const std::size_t sj_index = static_cast<std::size_t>(j);
      t.jacobian(i, j) = out[i].a.d[sj_index];
      t.hessian_row[j] += mu[i] * out[i].d[0].d[sj_index];
    }
  }
  return t;
}

}  // namespace rocket::ipopt
