#pragma once
// Builds the QP of one SQP iteration from the formulation (OcpConfig) and the current iterate.
// The QP is written in absolute variables (its solution is the next iterate):
//   x_{k+1} = A_k x_k + B_k u_k + b_k,   b_k = F(xbar_k, ubar_k) - A_k xbar_k - B_k ubar_k.
// Cost and constraints are quadratic / linear in (x, u), so with a Gauss-Newton Hessian only the
// dynamics and the descent-rate row's piece (set_descent_row) change between iterations;
// set_constant_terms() runs once per configuration.

#include <algorithm>
#include <cmath>
#include <limits>

#include "firmware/generated/rocket_dims.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_model.hpp"
#include "firmware/mpc/symmetric_eigen.hpp"
#include "firmware/qp/ocp_qp_objective.hpp"
#include "firmware/qp/qp_data.hpp"

namespace rocket::mpc {

// Cost J = sum_k (s_k - sr)'Q(s_k - sr) + (u_k - ur)'R(u_k - ur) + sum_j wr_j ((u_k,j - v_k,j) / h)^2
//          + fuel_weight h F_k  +  (s_N - sr)'Qf(s_N - sr),
// over the OCP state x = [s; v] (mpc/ocp_model.hpp: v = the previous interval's rate inputs), written as
// 0.5 z'Hz + g'z. Input bounds hard; state bounds and rows soft.
// Stage cost of node k (no exact-Hessian terms), rho_j = 2 wr_j / h^2 for rate input i = NU - NR + j:
//   Q = blkdiag(2 diag(w), diag(rho)), R = 2 diag(R) + rho_j at (i, i), S(i, NS + j) = -rho_j,
//   q = [-2 w .* sr; 0], r = -2 R .* ur + fuel_weight h e_thrust.
template <typename T, typename Dims>
void set_stage_cost(int k, const OcpConfig<T>& c, qp::OcpQpData<T, typename Dims::Qp>& d) {
  using Model = OcpModel<T, Dims>;
  constexpr int N = Dims::horizon, NS = Model::NS;
  const auto sk = static_cast<std::size_t>(k);
  const auto& w = (k == N) ? c.terminal_state_weight : c.state_weight;
  d.Q[sk].setZero();
  d.Q[sk].template topLeftCorner<NS, NS>() = (T(2) * w).asDiagonal();
  d.q[sk].setZero();
  d.q[sk].template head<NS>() = -T(2) * w.cwiseProduct(c.state_reference);
  if (k < N) {
    d.R[sk] = (T(2) * c.input_weight).asDiagonal();
    d.r[sk] = -T(2) * c.input_weight.cwiseProduct(c.input_reference);
    d.r[sk][gen::kThrust] += c.fuel_weight * c.interval;
    d.S[sk].setZero();
    for (int j = 0; j < Model::NR; ++j) {
      const int i = Model::kFirstRateInput + j;
      const T rho = T(2) * c.input_rate_weight[i] / (c.interval * c.interval);
      d.Q[sk](NS + j, NS + j) = rho;
      d.R[sk](i, i) += rho;
      d.S[sk](i, NS + j) = -rho;
    }
  }
}

// Row 0 of the landing layout, the descent-rate row vy + gain y >= -min: of its pieces, the sink-rate limit
// (sink_rate_gain, sink_rate_min; the exact-penalty weights soft_l1, soft_l2) and the two braking chords
// (braking_gain, braking_min near the ground, braking_upper_gain, braking_upper_min above; their own, lower
// weights: a preference, not a safety bound), the one with the lowest speed limit at the node's height, chosen
// per node at the linearization point (set_descent_row). Together they bound vy >= -min over the enabled pieces
// of (gain y + min): the intersection of the half-planes, a concave speed cap (a piecewise-linear braking
// curve), so a solution whose nodes keep off the junction heights also solves the NLP with every piece a row.
enum class DescentPiece : unsigned char { SinkRate, Braking, BrakingUpper };
inline constexpr DescentPiece kDescentPieces[] = {DescentPiece::SinkRate, DescentPiece::Braking,
                                                  DescentPiece::BrakingUpper};

template <typename T>
struct DescentRow {
  bool enabled = false;  // false: the piece is off in the formulation
  T gain = T(0);         // [1/s] coefficient of y
  T min = T(0);          // [m/s] vy >= -(gain y + min)
  T l1 = T(0);           // slack penalties
  T l2 = T(0);
};

template <typename T>
DescentRow<T> descent_row(const OcpConfig<T>& c, DescentPiece p) {
  if (p == DescentPiece::SinkRate) return {c.sink_rate_enabled, c.sink_rate_gain, c.sink_rate_min, c.soft_l1, c.soft_l2};
  if (p == DescentPiece::BrakingUpper)
    return {c.braking_upper_enabled(), c.braking_upper_gain, c.braking_upper_min, c.braking_soft_l1, c.braking_soft_l2};
  return {c.braking_enabled(), c.braking_gain, c.braking_min, c.braking_soft_l1, c.braking_soft_l2};
}

// The piece that holds row 0 at height y [m]: the enabled one with the lowest speed limit (the first in
// kDescentPieces at equal limits; the sink rate when all are off).
template <typename T>
DescentPiece descent_piece_at(const OcpConfig<T>& c, T y) {
  DescentPiece best = DescentPiece::SinkRate;
  bool found = false;
  T best_limit = T(0);  // [m/s]
  for (const DescentPiece p : kDescentPieces) {
    const DescentRow<T> r = descent_row(c, p);
    if (!r.enabled) continue;
    const T limit = r.gain * y + r.min;  // [m/s]
    if (!found || limit < best_limit) {
      best = p;
      best_limit = limit;
      found = true;
    }
  }
  return best;
}

// Row 0 of stage k (k >= 1) with the piece that holds at height y [m].
template <typename T, typename Dims>
void set_descent_row(int k, const OcpConfig<T>& c, T y, qp::OcpQpData<T, typename Dims::Qp>& d) {
  static_assert(Dims::ng >= 3, "the descent-rate row is row 0 of the landing layout");
  const auto sk = static_cast<std::size_t>(k);
  const DescentRow<T> r = descent_row(c, descent_piece_at(c, y));
  d.C[sk](0, gen::kVy) = T(1);
  d.C[sk](0, gen::kY) = r.gain;
  d.lg[sk][0] = (k > 0 && r.enabled) ? -r.min : -std::numeric_limits<T>::infinity();  // x_0 is data
  d.zl_g[sk][0] = d.zu_g[sk][0] = r.l1;
  d.Zl_g[sk][0] = d.Zu_g[sk][0] = r.l2;
}

template <typename T, typename Dims>
void set_constant_terms(const OcpConfig<T>& c, qp::OcpQpData<T, typename Dims::Qp>& d) {
  constexpr int N = Dims::horizon;
  const T inf = std::numeric_limits<T>::infinity();
  const auto& v = c.vehicle;
  // The plan's thrust floor (kept below thrust_max so that the bounds stay consistent).
  const T thrust_lo = std::min(std::max(v.thrust_min, c.thrust_floor), v.thrust_max);  // [N]
  for (int k = 0; k <= N; ++k) {
    const auto sk = static_cast<std::size_t>(k);
    set_stage_cost<T, Dims>(k, c, d);
    if (k < N) {
      d.lbu[sk] << thrust_lo, -v.nozzle_max;
      d.ubu[sk] << v.thrust_max, v.nozzle_max;
    }
  }

  if constexpr (Dims::nbx == 2) {  // landing: y >= floor, |alpha| <= alpha_max
    d.idxbx = {gen::kY, gen::kAlpha};
    d.soft_bx = {true, true};
    for (int k = 0; k <= N; ++k) {
      const auto sk = static_cast<std::size_t>(k);
      d.lbx[sk] << (c.ground_floor_enabled ? c.ground_floor : -inf), (c.alpha_bound_enabled ? -c.alpha_max : -inf);
      d.ubx[sk] << inf, (c.alpha_bound_enabled ? c.alpha_max : inf);
      d.Zl_bx[sk].setConstant(c.soft_l2);
      d.Zu_bx[sk].setConstant(c.soft_l2);
      d.zl_bx[sk].setConstant(c.soft_l1);
      d.zu_bx[sk].setConstant(c.soft_l1);
    }
  } else {
    static_assert(Dims::nbx == 0, "unknown state-bound layout");
  }

  if constexpr (Dims::ng == 3 || Dims::ng == 5) {  // landing: descent rate, glide-slope cone; 5: lateral speed
    for (int i = 0; i < Dims::ng; ++i) d.soft_g[static_cast<std::size_t>(i)] = true;
    const T xp = c.pad_x();
    for (int k = 0; k <= N; ++k) {
      const auto sk = static_cast<std::size_t>(k);
      d.C[sk].setZero();
      if (k < N) d.D[sk].setZero();
      // rows 1, 2: +-(x - xp) - slope * y <= offset
      d.C[sk](1, gen::kX) = T(1);
      d.C[sk](1, gen::kY) = -c.glide_slope;
      d.C[sk](2, gen::kX) = T(-1);
      d.C[sk](2, gen::kY) = -c.glide_slope;
      const bool active = k > 0;  // x_0 is data: no constraint can act on it
      const bool cone = active && c.glide_slope_enabled();
      d.lg[sk].setConstant(-inf);
      d.ug[sk].setConstant(inf);
      if (cone) {
        d.ug[sk][1] = c.glide_offset + xp;
        d.ug[sk][2] = c.glide_offset - xp;
      }
      if constexpr (Dims::ng >= 5) {
        // rows 3, 4: +-vx - gain * y <= lateral_speed_min, from the node at lateral_speed_onset on. The first
        // nodes' lateral speed is the estimate's: a row there that the plan cannot meet by tilting in time is
        // met by climbing (the row loosens with y), a thrust spike near the pad against a noisy estimate.
        // The relative 1e-9 keeps a node whose time equals the onset (5 x 0.1 against 0.5) despite round-off.
        const bool lateral = active && c.lateral_speed_enabled() &&
                             static_cast<T>(k) * c.interval >= c.lateral_speed_onset * (T(1) - T(1e-9));
        d.C[sk](3, gen::kVx) = T(1);
        d.C[sk](3, gen::kY) = -c.lateral_speed_gain;
        d.C[sk](4, gen::kVx) = T(-1);
        d.C[sk](4, gen::kY) = -c.lateral_speed_gain;
        if (lateral) d.ug[sk][3] = d.ug[sk][4] = c.lateral_speed_min;
      }
      d.Zl_g[sk].setConstant(c.soft_l2);
      d.Zu_g[sk].setConstant(c.soft_l2);
      d.zl_g[sk].setConstant(c.soft_l1);
      d.zu_g[sk].setConstant(c.soft_l1);
      // row 0: the descent-rate row, its piece at y = 0 until a linearization point chooses (SqpSolver::linearize)
      set_descent_row<T, Dims>(k, c, T(0), d);
    }
  } else {
    static_assert(Dims::ng == 0, "unknown general-constraint layout");
  }
}

// Linearizes the dynamics of interval k at (xbar, ubar) (OCP states); returns F(xbar, ubar) in s_next.
template <typename T, typename Dims>
void set_stage_dynamics(int k, const typename OcpModel<T, Dims>::State& xbar, const model::Input<T>& ubar,
                        const model::ModelParams<T>& p, T h, qp::OcpQpData<T, typename Dims::Qp>& d,
                        typename OcpModel<T, Dims>::State& s_next) {
  const auto sk = static_cast<std::size_t>(k);
  OcpModel<T, Dims>::template step_with_sensitivities<Dims::substeps>(xbar, ubar, p, h, s_next, d.A[sk], d.B[sk]);
  d.b[sk] = s_next - d.A[sk] * xbar - d.B[sk] * ubar;
}

// Exact-Hessian stage k: M = H_cost + H_dyn + shift W (project = true: then projected onto
// {eig >= floor}), and the linear terms re-centred so that the QP model keeps the NLP gradient at
// zbar = [xbar; ubar]. W = diag(|Q_ii|, |R_jj|) of the stage cost, floored at 1e-6 of its largest
// entry: the inertia correction is a uniform shift in variables scaled to unit cost curvature, so it
// distorts a thrust in N (weight 1e-4 per N^2) no more than an attitude in rad (weight 30):
//   q = grad J(zbar) - M zbar.   H_dyn = Hessian of pi_k' F(x_k, u_k) ((nx + nu) square, [x; u] order).
template <typename T, typename Dims>
void set_stage_exact_hessian(int k, const OcpConfig<T>& c, const typename OcpModel<T, Dims>::State& xbar,
                             const model::Input<T>& ubar, const typename OcpModel<T, Dims>::StateInputHessian& H_dyn,
                             T min_eigenvalue, qp::OcpQpData<T, typename Dims::Qp>& d, bool project = true,
                             T shift = T(0)) {
  constexpr int NX = Dims::nx, NU = Dims::nu;
  const auto sk = static_cast<std::size_t>(k);
  set_stage_cost<T, Dims>(k, c, d);
  typename OcpModel<T, Dims>::StateInputHessian M = H_dyn;
  M.template topLeftCorner<NX, NX>() += d.Q[sk];
  M.template bottomRightCorner<NU, NU>() += d.R[sk];
  M.template bottomLeftCorner<NU, NX>() += d.S[sk];
  M.template topRightCorner<NX, NU>() += d.S[sk].transpose();
  if (shift > T(0)) {
    Eigen::Matrix<T, NX + NU, 1> w;
    w << d.Q[sk].diagonal().cwiseAbs(), d.R[sk].diagonal().cwiseAbs();
    M.diagonal() += shift * w.cwiseMax(T(1e-6) * w.maxCoeff());
  }
  if (project) {
    Eigen::Matrix<T, NX + NU, 1> lambda;
    typename OcpModel<T, Dims>::StateInputHessian V;
    (void)symmetric_eigen<T, NX + NU>(M, lambda, V);
    const T floor = min_eigenvalue * std::fmax(T(1), lambda.cwiseAbs().maxCoeff());
    if (lambda.minCoeff() < floor) {
      lambda = lambda.cwiseMax(floor);
      M = V * lambda.asDiagonal() * V.transpose();
    }
  }
  Eigen::Matrix<T, NX + NU, 1> z;
  z << xbar, ubar;
  Eigen::Matrix<T, NX + NU, 1> grad;
  grad << d.Q[sk] * xbar + d.S[sk].transpose() * ubar + d.q[sk], d.R[sk] * ubar + d.S[sk] * xbar + d.r[sk];
  const Eigen::Matrix<T, NX + NU, 1> lin = grad - M * z;
  d.Q[sk] = M.template topLeftCorner<NX, NX>();
  d.S[sk] = M.template bottomLeftCorner<NU, NX>();
  d.R[sk] = M.template bottomRightCorner<NU, NU>();
  d.q[sk] = lin.template head<NX>();
  d.r[sk] = lin.template tail<NU>();
}

// QP objective of the data at (x, u) with the optimal slacks (qp/ocp_qp_objective.hpp; equal to the value the
// QP solver reports for the same point, constant x_0 terms included).
template <typename T, typename Dims, typename XArray, typename UArray>
T ocp_objective(const qp::OcpQpData<T, typename Dims::Qp>& d, const XArray& x, const UArray& u) {
  return qp::ocp_qp_objective(d, x, u);
}

// The formulation's cost J (set_stage_cost's, with its constant terms), without the soft penalties.
// x: OCP states (mpc/ocp_model.hpp).
template <typename T, typename Dims, typename XArray, typename UArray>
T formulation_cost(const OcpConfig<T>& c, const XArray& x, const UArray& u) {
  using Model = OcpModel<T, Dims>;
  constexpr int N = Dims::horizon, NS = Model::NS;
  T J = T(0);
  for (int k = 0; k <= N; ++k) {
    const auto sk = static_cast<std::size_t>(k);
    const model::State<T> e = x[sk].template head<NS>() - c.state_reference;
    J += e.dot(((k == N) ? c.terminal_state_weight : c.state_weight).cwiseProduct(e));
    if (k < N) {
      const model::Input<T> v = u[sk] - c.input_reference;
      J += v.dot(c.input_weight.cwiseProduct(v)) + c.fuel_weight * c.interval * u[sk][gen::kThrust];
      for (int j = 0; j < Model::NR; ++j) {
        const int i = Model::kFirstRateInput + j;
        const T rate = (u[sk][i] - x[sk][NS + j]) / c.interval;
        J += c.input_rate_weight[i] * rate * rate;
      }
    }
  }
  return J;
}

// The NLP objective: the formulation's cost plus the soft penalties at their optimal slacks, independent of
// the Hessian in the QP data and of the descent-rate row's pieces in it: the NLP holds every piece at every
// node k >= 1 (the QP the one of the linearization point's height, set_descent_row).
template <typename T, typename Dims, typename XArray, typename UArray>
T nlp_objective(const OcpConfig<T>& c, const qp::OcpQpData<T, typename Dims::Qp>& d, const XArray& x,
                const UArray& u) {
  if constexpr (Dims::ng >= 3) {
    T J = formulation_cost<T, Dims>(c, x, u) + qp::ocp_qp_optimal_slack_penalties(d, x, u, 0);
    for (const DescentPiece p : kDescentPieces) {
      const DescentRow<T> r = descent_row(c, p);
      if (!r.enabled) continue;
      for (int k = 1; k <= Dims::horizon; ++k) {
        const auto& xk = x[static_cast<std::size_t>(k)];
        const T violation = -r.min - (xk[gen::kVy] + r.gain * xk[gen::kY]);  // [m/s]
        if (violation > T(0)) J += qp::slack_penalty(violation, r.l1, r.l2);
      }
    }
    return J;
  } else {
    return formulation_cost<T, Dims>(c, x, u) + qp::ocp_qp_optimal_slack_penalties(d, x, u);
  }
}

}  // namespace rocket::mpc
