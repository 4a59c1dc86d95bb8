#include "host_sim/ipopt/fuel_optimal_tnlp.hpp"

#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "firmware/common/trig.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"
#include "host_sim/ipopt/rk4_interval_derivatives.hpp"

namespace rocket::ipopt {
namespace {

constexpr int M = kFuelOptimalSubsteps;
constexpr double kInf = 2e19;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19)

std::size_t idx(int i) { return static_cast<std::size_t>(i); }

}  // namespace

FuelOptimalTnlp::FuelOptimalTnlp(const FuelOptimalProblem& problem)
    : problem_(problem), params_(model::model_parameters(problem.vehicle)), N_(problem.nodes) {
  for (int k = 1; k < N_; ++k) {
    if (problem_.sink_rate_row) rows_.push_back({RowKind::SinkRate, k, 0.0});
  }
  for (int k = 1; k < N_; ++k) {
    rows_.push_back({RowKind::Corner, k, -1.0});
    if (problem_.vehicle.width > 0.0) rows_.push_back({RowKind::Corner, k, 1.0});  // w = 0: the corners coincide
  }
  for (int k = 1; k < N_; ++k) {
    for (const double side : {-1.0, 1.0}) {
      if (problem_.glide_slope_rows) rows_.push_back({RowKind::GlideSlope, k, side});
      if (problem_.lateral_speed_rows) rows_.push_back({RowKind::LateralSpeed, k, side});
    }
  }
  // Jacobian: defect 0 ([B_0], dF/dh, -I), defects k >= 1 ([A_k B_k], dF/dh, -I), two entries per link and
  // per path row.
  nnz_jac_ = NX * (NU + 1) + NX + (N_ - 1) * (NX * (NZ + 1) + NX) + 2 * (N_ - 1) + 2 * static_cast<int>(rows_.size());
  // Hessian (lower triangle): the dense [u_0; h_0] block and the dense [x_k; u_k; h_k] blocks.
  nnz_hess_ = (NU + 1) * (NU + 2) / 2 + (N_ - 1) * kStage * (kStage + 1) / 2;
}

FuelOptimalTnlp::LinearRow FuelOptimalTnlp::linear_row(const PathRow& r) const {
  const FuelOptimalProblem& p = problem_;
  switch (r.kind) {
    case RowKind::SinkRate:
      return {gen::kVy, p.sink_rate_gain, 1.0, 0.0, -p.sink_rate_min};
    case RowKind::GlideSlope:
      return {gen::kX, p.glide_slope, -r.side, -r.side * p.pad_x, -p.glide_offset};
    case RowKind::LateralSpeed:
      return {gen::kVx, p.lateral_speed_gain, -r.side, 0.0, -p.lateral_speed_min};
    case RowKind::Corner:
      break;
  }
  return {};
}

void FuelOptimalTnlp::set_guess(const FuelOptimalTrajectory& guess) {
  guess_ = guess;
  if (!guess_.x.empty()) guess_.x[0] = problem_.x0;
  has_solution_ = false;
  solver_return_ = Ipopt::UNASSIGNED;
}

model::State<double> FuelOptimalTnlp::state_at(const Ipopt::Number* v, int k) const {
  if (k == 0) return problem_.x0;
  return Eigen::Map<const model::State<double>>(v + x_index(k));
}

model::Input<double> FuelOptimalTnlp::input_at(const Ipopt::Number* v, int k) const {
  return Eigen::Map<const model::Input<double>>(v + u_index(k));
}

bool FuelOptimalTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                   Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = this->n();
  m = this->m();
  nnz_jac_g = nnz_jac_;
  nnz_h_lag = nnz_hess_;
  index_style = C_STYLE;
  return true;
}

bool FuelOptimalTnlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                      Ipopt::Number* g_l, Ipopt::Number* g_u) {
  if (n != this->n() || m != this->m()) return false;
  const FuelOptimalProblem& p = problem_;
  for (int i = 0; i < n; ++i) {
    x_l[i] = -kInf;
    x_u[i] = kInf;
  }
  const double nodes = static_cast<double>(N_);
  for (int k = 0; k < N_; ++k) {
    x_l[u_index(k) + gen::kThrust] = p.thrust_min;
    x_u[u_index(k) + gen::kThrust] = p.thrust_max;
    x_l[u_index(k) + gen::kNozzle] = -p.nozzle_max;
    x_u[u_index(k) + gen::kNozzle] = p.nozzle_max;
    x_l[h_index(k)] = p.t_lower / nodes;
    x_u[h_index(k)] = p.t_upper / nodes;
  }
  for (int k = 1; k < N_; ++k) {
    x_l[x_index(k) + gen::kAlpha] = -p.alpha_max;
    x_u[x_index(k) + gen::kAlpha] = p.alpha_max;
    if (p.ground_row) x_l[x_index(k) + gen::kY] = 0.0;
  }
  // Terminal node: on the pad, upright, at rest but for the designed sink rate.
  const int xN = x_index(N_);
  const double fixed[NX] = {p.pad_x, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < NX; ++i) {
    x_l[xN + i] = fixed[i];
    x_u[xN + i] = fixed[i];
  }
  x_l[xN + gen::kVy] = -p.touchdown_vy;
  x_u[xN + gen::kVy] = 0.0;

  for (int i = 0; i < N_ * NX + (N_ - 1); ++i) {  // defects and links
    g_l[i] = 0.0;
    g_u[i] = 0.0;
  }
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    g_l[path_row(j)] = rows_[j].kind == RowKind::Corner ? 0.0 : linear_row(rows_[j]).lower;
    g_u[path_row(j)] = kInf;
  }
  return true;
}

bool FuelOptimalTnlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                         Ipopt::Number* /*z_L*/, Ipopt::Number* /*z_U*/, Ipopt::Index /*m*/,
                                         bool init_lambda, Ipopt::Number* /*lambda*/) {
  if (init_z || init_lambda || !init_x || n != this->n()) return false;  // primal start only
  if (guess_.u.size() != idx(N_) || guess_.x.size() != idx(N_) + 1) return false;
  const double h = guess_.interval();
  for (int k = 0; k < N_; ++k) {
    Eigen::Map<model::Input<double>>(x + u_index(k)) = guess_.u[idx(k)];
    x[h_index(k)] = h;
    Eigen::Map<model::State<double>>(x + x_index(k + 1)) = guess_.x[idx(k) + 1];
  }
  return true;
}

bool FuelOptimalTnlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number& obj_value) {
  if (n != this->n()) return false;
  double sum = 0.0;
  for (int k = 0; k < N_; ++k) sum += x[h_index(k)] * x[u_index(k) + gen::kThrust];
  obj_value = sum;
  return std::isfinite(obj_value);
}

bool FuelOptimalTnlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number* grad_f) {
  if (n != this->n()) return false;
  for (int i = 0; i < n; ++i) grad_f[i] = 0.0;
  for (int k = 0; k < N_; ++k) {
    grad_f[u_index(k) + gen::kThrust] = x[h_index(k)];
    grad_f[h_index(k)] = x[u_index(k) + gen::kThrust];
  }
  return true;
}

bool FuelOptimalTnlp::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index m,
                             Ipopt::Number* g) {
  if (n != this->n() || m != this->m()) return false;
  for (int k = 0; k < N_; ++k) {
    const model::State<double> next = model::rk4_step<M>(state_at(x, k), input_at(x, k), params_, x[h_index(k)]);
    Eigen::Map<model::State<double>>(g + NX * k) = next - state_at(x, k + 1);
  }
  for (int k = 1; k < N_; ++k) g[N_ * NX + k - 1] = x[h_index(k)] - x[h_index(k - 1)];
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const PathRow& r = rows_[j];
    const model::State<double> s = state_at(x, r.node);
    if (r.kind == RowKind::Corner) {
      g[path_row(j)] = corner_height(s, problem_.vehicle, r.side);
    } else {
      const LinearRow l = linear_row(r);
      g[path_row(j)] = l.coefficient_y * s[gen::kY] + l.coefficient_other * s[l.other] - l.offset;
    }
  }
  return true;
}

bool FuelOptimalTnlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index m,
                                 Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                 Ipopt::Number* values) {
  if (n != this->n() || m != this->m() || nele_jac != nnz_jac_) return false;
  int e = 0;
  if (values == nullptr) {
    for (int k = 0; k < N_; ++k) {
      // d defect_k / d[x_k; u_k; h_k] (k = 0: [u_0; h_0] only), column-major over the block; -I on x_{k+1}.
      const int first_col = k == 0 ? NX : 0;
      const int base = k == 0 ? u_index(0) - NX : x_index(k);
      for (int c = first_col; c < NZ + 1; ++c) {
        for (int r = 0; r < NX; ++r) {
          iRow[e] = NX * k + r;
          jCol[e] = base + c;
          ++e;
        }
      }
      for (int r = 0; r < NX; ++r) {
        iRow[e] = NX * k + r;
        jCol[e] = x_index(k + 1) + r;
        ++e;
      }
    }
    for (int k = 1; k < N_; ++k) {
      iRow[e] = N_ * NX + k - 1;
      jCol[e] = h_index(k - 1);
      ++e;
      iRow[e] = N_ * NX + k - 1;
      jCol[e] = h_index(k);
      ++e;
    }
    for (std::size_t j = 0; j < rows_.size(); ++j) {
      const PathRow& r = rows_[j];
      iRow[e] = path_row(j);
      jCol[e] = x_index(r.node) + gen::kY;
      ++e;
      iRow[e] = path_row(j);
      jCol[e] = x_index(r.node) + (r.kind == RowKind::Corner ? gen::kAlpha : linear_row(r).other);
      ++e;
    }
    return e == nnz_jac_;
  }
  for (int k = 0; k < N_; ++k) {
    const model::State<double> s = state_at(x, k);
    const model::Input<double> u = input_at(x, k);
    const double h = x[h_index(k)];
    model::State<double> next;
    model::StateInputJacobian<double> AB;  // nx x nz, dF/d[x_k; u_k]
    model::rk4_step_with_sensitivities<M>(s, u, params_, h, next, AB);
    model::State<double> next_h;
    model::State<double> dF_dh;  // [state units / s]
    rk4_step_interval_derivative<M>(s, u, params_, h, next_h, dF_dh);
    const int first_col = k == 0 ? NX : 0;
    for (int c = first_col; c < NZ; ++c) {
      for (int r = 0; r < NX; ++r) values[e++] = AB(r, c);
    }
    for (int r = 0; r < NX; ++r) values[e++] = dF_dh[r];
    for (int r = 0; r < NX; ++r) values[e++] = -1.0;
  }
  for (int k = 1; k < N_; ++k) {
    values[e++] = -1.0;
    values[e++] = 1.0;
  }
  for (const PathRow& r : rows_) {
    if (r.kind != RowKind::Corner) {
      const LinearRow l = linear_row(r);
      values[e++] = l.coefficient_y;
      values[e++] = l.coefficient_other;
    } else {
      // d/dalpha [y + (L/2)(1 - cos alpha) + side (w/2) sin alpha]
      const double alpha = x[x_index(r.node) + gen::kAlpha];
      values[e++] = 1.0;
      values[e++] = 0.5 * problem_.vehicle.length * ::rocket::math::sin(alpha) +
                    r.side * 0.5 * problem_.vehicle.width * ::rocket::math::cos(alpha);
    }
  }
  return e == nnz_jac_;
}

bool FuelOptimalTnlp::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number obj_factor,
                             Ipopt::Index m, const Ipopt::Number* lambda, bool /*new_lambda*/,
                             Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
                             Ipopt::Number* values) {
  if (n != this->n() || m != this->m() || nele_hess != nnz_hess_) return false;
  int e = 0;
  if (values == nullptr) {
    for (int r = 0; r < NU + 1; ++r) {  // [u_0; h_0]
      for (int c = 0; c <= r; ++c) {
        iRow[e] = u_index(0) + r;
        jCol[e] = u_index(0) + c;
        ++e;
      }
    }
    for (int k = 1; k < N_; ++k) {  // [x_k; u_k; h_k]
      for (int r = 0; r < kStage; ++r) {
        for (int c = 0; c <= r; ++c) {
          iRow[e] = x_index(k) + r;
          jCol[e] = x_index(k) + c;
          ++e;
        }
      }
    }
    return e == nnz_hess_;
  }
  // Corner rows: d^2/dalpha^2 [y + (L/2)(1 - cos alpha) + side (w/2) sin alpha], weighted by their multipliers.
  std::vector<double> alpha_curvature(idx(N_) + 1, 0.0);  // per node
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const PathRow& r = rows_[j];
    if (r.kind != RowKind::Corner) continue;  // linear
    const double alpha = x[x_index(r.node) + gen::kAlpha];
    alpha_curvature[idx(r.node)] += lambda[path_row(j)] * (0.5 * problem_.vehicle.length * ::rocket::math::cos(alpha) -
                                                          r.side * 0.5 * problem_.vehicle.width * ::rocket::math::sin(alpha));
  }
  constexpr int kF = NX + gen::kThrust;  // F_k in the [s; u; h] block
  constexpr int kH = NZ;                 // h_k in the block
  for (int k = 0; k < N_; ++k) {
    const model::State<double> s = state_at(x, k);
    const model::Input<double> u = input_at(x, k);
    const double h = x[h_index(k)];
    const model::State<double> mu = Eigen::Map<const model::State<double>>(lambda + NX * k);
    // Hessian of lambda_k' F + obj_factor h_k F_k over w = [x_k; u_k; h_k] (9 x 9)
    Eigen::Matrix<double, kStepArgs, kStepArgs> H = Eigen::Matrix<double, kStepArgs, kStepArgs>::Zero();
    model::StateInputHessian<double> Hzz;  // over [x_k; u_k]
    model::rk4_step_lagrangian_hessian<M>(s, u, params_, h, mu, Hzz);
    H.topLeftCorner<NZ, NZ>() = Hzz;
    const StepIntervalTerms terms = rk4_step_interval_terms<M>(s, u, params_, h, mu);
    H.row(kH) = terms.hessian_row.transpose();
    H.col(kH) = terms.hessian_row;
    H(kH, kF) += obj_factor;
    H(kF, kH) += obj_factor;
    if (k == 0) {
      for (int r = NX; r < kStepArgs; ++r) {
        for (int c = NX; c <= r; ++c) values[e++] = H(r, c);
      }
      continue;
    }
    H(gen::kAlpha, gen::kAlpha) += alpha_curvature[idx(k)];
    for (int r = 0; r < kStepArgs; ++r) {
      for (int c = 0; c <= r; ++c) values[e++] = H(r, c);
    }
  }
  return e == nnz_hess_;
}

void FuelOptimalTnlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                        const Ipopt::Number* /*z_L*/, const Ipopt::Number* /*z_U*/,
                                        Ipopt::Index /*m*/, const Ipopt::Number* /*g*/,
                                        const Ipopt::Number* /*lambda*/, Ipopt::Number /*obj_value*/,
                                        const Ipopt::IpoptData* /*ip_data*/,
                                        Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  solver_return_ = status;
  if (n != this->n() || x == nullptr) return;
  solution_.T = 0.0;
  for (int k = 0; k < N_; ++k) solution_.T += x[h_index(k)];
  solution_.x.assign(idx(N_) + 1, problem_.x0);
  solution_.u.assign(idx(N_), model::Input<double>::Zero());
  for (int k = 0; k < N_; ++k) {
    solution_.u[idx(k)] = input_at(x, k);
    solution_.x[idx(k) + 1] = state_at(x, k + 1);
  }
  has_solution_ = true;
}

}  // namespace rocket::ipopt
